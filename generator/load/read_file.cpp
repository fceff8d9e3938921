#include "load/read_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace phongc::load {

Result<std::string> read_file(const std::filesystem::path& path, std::size_t max_bytes) {
  const int descriptor = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (descriptor < 0) return make<diag::CannotReadInput>(std::strerror(errno)).in(path.string());
  auto text = read_file(descriptor, max_bytes, path.string());
  ::close(descriptor);
  return text;
}

Result<std::string> read_file(int descriptor, std::size_t max_bytes, const std::string& name) {
  // read(2) rather than iostreams: a failed read must leave errno meaningful
  // (a directory opens fine and only fails, with EISDIR, when read).
  std::string text;
  char buffer[1 << 16];
  // Reads at most one byte past the cap: enough to know it was exceeded,
  // however large (or endless, like /dev/zero) the file is.
  for (;;) {
    const ssize_t n = ::read(descriptor, buffer, std::min(sizeof buffer, max_bytes + 1 - text.size()));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return make<diag::CannotReadInput>(std::strerror(errno)).in(name);
    if (n == 0) return text;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) return make<diag::InputTooLarge>(max_bytes).in(name);
  }
}

}  // namespace phongc::load
