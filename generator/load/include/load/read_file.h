#pragma once
#include <cstddef>
#include <filesystem>
#include <string>

#include "common/diagnostic.h"

namespace phongc::load {

// The whole file as bytes; on failure a diagnostic naming the file and the
// system's reason (strerror), with no location. A file longer than
// `max_bytes` is refused after reading max_bytes + 1 of it.
Result<std::string> read_file(const std::filesystem::path& path, std::size_t max_bytes);

}  // namespace phongc::load
