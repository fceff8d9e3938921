#include "load/read_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace phongc::load {

Result<std::string> read_file(const std::filesystem::path& path, std::size_t max_bytes) {
  auto failure = [&] { return make<diag::CannotReadInput>(std::strerror(errno)).in(path.string()); };
  // stdio rather than iostreams: a failed read must leave errno meaningful
  // (a directory opens fine and only fails, with EISDIR, when read).
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) return failure();
  std::string text;
  char buffer[1 << 16];
  // Reads at most one byte past the cap: enough to know it was exceeded,
  // however large (or endless, like /dev/zero) the file is.
  while (std::size_t n = std::fread(buffer, 1, std::min(sizeof buffer, max_bytes + 1 - text.size()), file.get())) {
    text.append(buffer, n);
    if (text.size() > max_bytes) return make<diag::InputTooLarge>(max_bytes).in(path.string());
  }
  if (std::ferror(file.get())) return failure();
  return text;
}

}  // namespace phongc::load
