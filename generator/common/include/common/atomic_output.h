#pragma once
// Writes a command's outputs all-or-nothing, each keeping its kind:
//
// 1. Every destination is checked before any is touched: a directory, a
//    block device, an input of the command, or a path given twice (after
//    resolving symlinks) is refused (kind input: exit 2).
// 2. Regular files (new or existing) are written to temporary files beside
//    their destination, which are renamed into place only once every one
//    has been written. A symlink is resolved and its target replaced, so the
//    link stays a link; an existing file keeps its permission bits. An
//    existing file whose bytes already are the new contents is left
//    untouched (its timestamp too), so nothing downstream of it rebuilds.
// 3. Character devices (/dev/null, a terminal), FIFOs and "-" (stdout) are
//    written directly, last, so a failure before them leaves nothing behind.
//    They are never renamed over: `-o /dev/null` leaves /dev/null a device.
//
// The renames of step 2 cannot fail for a reason the temporary files did
// not already meet (same directory, same permissions), so a failure leaves
// every destination as it was and no temporary file behind.
#include <filesystem>
#include <string>
#include <vector>

#include "common/diagnostic.h"

namespace phongc {

struct OutputFile {
  std::filesystem::path path;  // "-" is standard output.
  std::string contents;        // Bytes, written verbatim.
  std::string role;            // How the command line names it ("-o", "--glsl"), for messages.
};

// Returns an empty vector on success, else the diagnostics. `inputs` are the
// files the command read: no output may be one of them.
std::vector<Diagnostic> write_outputs(const std::vector<OutputFile>& files,
                                      const std::vector<std::filesystem::path>& inputs = {});

// Step 1 alone (the contents unused): what write_outputs would refuse before
// writing anything, so a command that works for minutes first (check) can
// refuse its destinations at once. write_outputs checks them again.
std::vector<Diagnostic> check_outputs(const std::vector<OutputFile>& files,
                                      const std::vector<std::filesystem::path>& inputs = {});

}  // namespace phongc
