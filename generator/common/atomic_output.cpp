#include "common/atomic_output.h"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <cstdlib>

namespace phongc {
namespace {

// Creates a unique temporary file next to `destination` (same directory, so
// the final rename cannot cross a file system) and writes `contents` to it.
std::string write_temporary(const std::filesystem::path& destination, const std::string& contents,
                            std::string& error) {
  std::string pattern = destination.string() + ".tmp.XXXXXX";
  int fd = ::mkstemp(pattern.data());
  if (fd < 0) {
    error = fmt::format("cannot create a temporary file for '{}': {}", destination.string(), std::strerror(errno));
    return {};
  }
  const char* data = contents.data();
  size_t left = contents.size();
  while (left > 0) {
    ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      error = fmt::format("cannot write '{}': {}", destination.string(), std::strerror(errno));
      ::close(fd);
      ::unlink(pattern.c_str());
      return {};
    }
    data += written;
    left -= static_cast<size_t>(written);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    error = fmt::format("cannot write '{}': {}", destination.string(), std::strerror(errno));
    ::unlink(pattern.c_str());
    return {};
  }
  // mkstemp creates 0600; outputs are ordinary files, so honour the umask.
  mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(pattern.c_str(), 0666 & ~mask);
  return pattern;
}

}  // namespace

std::vector<Diagnostic> write_atomically(const std::vector<OutputFile>& files) {
  std::vector<std::string> temporaries;
  auto discard = [&] {
    for (const auto& t : temporaries) ::unlink(t.c_str());
  };
  for (const auto& file : files) {
    std::string error;
    std::string temporary = write_temporary(file.path, file.contents, error);
    if (temporary.empty()) {
      discard();
      return {internal_error(error)};
    }
    temporaries.push_back(std::move(temporary));
  }
  for (size_t i = 0; i < files.size(); ++i) {
    if (std::rename(temporaries[i].c_str(), files[i].path.c_str()) != 0) {
      std::string error = fmt::format("cannot write '{}': {}", files[i].path.string(), std::strerror(errno));
      // Files already renamed stay; those not yet renamed are discarded.
      for (size_t j = i; j < files.size(); ++j) ::unlink(temporaries[j].c_str());
      return {internal_error(error)};
    }
  }
  return {};
}

}  // namespace phongc
