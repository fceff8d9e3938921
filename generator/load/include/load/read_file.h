#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "common/diagnostic.h"

namespace phongc::load {

// The whole file as bytes; on failure a diagnostic naming the file and the
// system's reason (strerror), with no location. A file longer than
// `max_bytes` is refused after reading max_bytes + 1 of it.
Result<std::string> read_file(const std::filesystem::path& path, std::size_t max_bytes);
// The same from a file already open (the cache opens its entries itself,
// never following a link); `name` is the file the diagnostics name.
Result<std::string> read_file(int descriptor, std::size_t max_bytes, const std::string& name);

// The file read as read_file does and parsed by `parse` (load_scene,
// load_samples), whose diagnostics then name the file by its path.
template <class T>
Result<T> parse_file(const std::filesystem::path& path, std::size_t max_bytes,
                     Result<T> (*parse)(std::string_view text, const std::string& file_name)) {
  Result<std::string> text = read_file(path, max_bytes);
  if (!text) return text.errors();
  return parse(*text, path.string());
}

}  // namespace phongc::load
