#pragma once
#include <filesystem>
#include <string>

#include "common/diagnostic.h"

namespace phongc::load {

// The whole file as bytes; on failure a diagnostic naming the file and the
// system's reason (strerror), with no location.
Result<std::string> read_file(const std::filesystem::path& path);

}  // namespace phongc::load
