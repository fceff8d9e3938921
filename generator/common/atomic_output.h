#pragma once
// Writes a set of output files all-or-nothing: each goes to a temporary file
// beside its destination and is renamed into place only once every one has
// been written, so a failure never leaves a half-written or stale mix behind.
#include <filesystem>
#include <string>
#include <vector>

#include "common/diagnostic.h"

namespace phongc {

struct OutputFile {
  std::filesystem::path path;
  std::string contents;  // Bytes, written verbatim.
};

// Returns an empty vector on success, else the diagnostics; on failure no
// destination is touched and no temporary file is left.
std::vector<Diagnostic> write_atomically(const std::vector<OutputFile>& files);

}  // namespace phongc
