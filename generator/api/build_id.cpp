#include "api/build_id.h"

#include <phongc/phongc.hpp>

#include "api/hash.h"

namespace phongc::api {

const std::optional<std::string>& build_id() {
  // /proc/self/exe rather than a version number alone: a rebuilt phongc
  // whose version did not change must not read the entries of the old one.
  static const std::optional<std::string> id = []() -> std::optional<std::string> {
    auto executable = hash_file_hex("/proc/self/exe");
    if (!executable) return std::nullopt;
    return version() + "\n" + *executable;
  }();
  return id;
}

}  // namespace phongc::api
