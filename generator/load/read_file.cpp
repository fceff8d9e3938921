#include "load/read_file.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace phongc::load {

Result<std::string> read_file(const std::filesystem::path& path) {
  auto failure = [&] {
    return Diagnostic{path.string(), {}, std::nullopt, fmt::format("cannot read the file: {}", std::strerror(errno))};
  };
  // stdio rather than iostreams: a failed read must leave errno meaningful
  // (a directory opens fine and only fails, with EISDIR, when read).
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) return failure();
  std::string text;
  char buffer[1 << 16];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, file.get())) text.append(buffer, n);
  if (std::ferror(file.get())) return failure();
  return text;
}

}  // namespace phongc::load
