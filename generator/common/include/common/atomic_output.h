#pragma once
// Writes a command's outputs all-or-nothing, each keeping its kind:
//
// 1. Every destination is checked before any is touched: a directory, a
//    block device, an input of the command, or a path given twice (after
//    resolving symlinks) is refused (kind input: exit 2).
// 2. Regular files (new or existing) are written to hidden temporary files
//    beside their destination (".NAME.phongc-XXXXXX", NAME shortened to fit
//    NAME_MAX), and only once every one has been written are they put in
//    place, each swapped with the old file in one step (RENAME_EXCHANGE;
//    where the file system cannot, the old file is hard-linked or renamed
//    aside first). A symlink is resolved and its target replaced, so the
//    link stays a link; an existing file keeps its permission bits (never
//    setuid, setgid or sticky) and, where the process may, its owner and
//    group. An existing file whose bytes already are the new contents is
//    left untouched (its timestamp too), so nothing downstream of it
//    rebuilds.
// 3. Character devices (/dev/null, a terminal), FIFOs and "-" (stdout) are
//    written directly, last. They are never renamed over: `-o /dev/null`
//    leaves /dev/null a device.
//
// If anything fails after step 1 (a file that cannot be replaced, being
// immutable or a mount point; a direct write to /dev/full), every regular
// file put in place is swapped back: the command fails with every old file
// as it was, and no temporary file behind. What was written to a device,
// FIFO or stdout cannot be taken back.
//
// What an interrupt can leave: with defer_interrupts_during_writes(), a
// SIGINT, SIGTERM, SIGHUP or SIGQUIT during step 2 ends the process only
// after it, and during step 3 after restoring the old files, so nothing.
// SIGKILL, a crash or a power cut during steps 2 and 3 can leave some
// destinations new and others old, and temporaries beside them.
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

// For a program's main(), before it starts any thread: the interrupt signals
// above (those not ignored) are then taken by a thread of their own, which
// ends the process with the signal as before, but never while write_outputs
// is in step 2, and only after restoring its old files in step 3.
void defer_interrupts_during_writes();

// Step 1 alone (the contents unused): what write_outputs would refuse before
// writing anything, so a command that works for minutes first (check) can
// refuse its destinations at once. write_outputs checks them again.
std::vector<Diagnostic> check_outputs(const std::vector<OutputFile>& files,
                                      const std::vector<std::filesystem::path>& inputs = {});

}  // namespace phongc
