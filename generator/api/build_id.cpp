#include "api/build_id.h"

#include <phongc/phongc.hpp>

#include "api/hash.h"
#include "load/read_file.h"

namespace phongc::api {

const std::optional<std::string>& build_id() {
  // /proc/self/exe rather than a version number alone: a rebuilt phongc
  // whose version did not change must not read the entries of the old one.
  static const std::optional<std::string> id = []() -> std::optional<std::string> {
    auto executable = load::read_file("/proc/self/exe", std::size_t{1} << 30);
    if (!executable) return std::nullopt;
    return version() + "\n" + hash_hex(*executable);
  }();
  return id;
}

}  // namespace phongc::api
