#pragma once
// The bundled examples/, as the library tests read them.
#include <filesystem>
#include <string>

namespace phongc::api_test {

inline std::string example(const std::string& name) {
  return (std::filesystem::path(PHONGC_SOURCE_DIR) / "examples" / (name + ".json")).string();
}

}  // namespace phongc::api_test
