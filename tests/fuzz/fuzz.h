#pragma once
// What the fuzz targets count as a finding, beyond a crash or a sanitizer
// report: a refusal without a diagnostic, or an internal error.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string_view>
#include <vector>

#include "common/diagnostic.h"

namespace phongc::fuzz {

inline std::string_view text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Prints the diagnostics and traps, which libFuzzer reports as a crash.
[[noreturn]] inline void finding(const char* what, const std::vector<Diagnostic>& diagnostics = {}) {
  std::fprintf(stderr, "fuzz finding: %s\n%s\n", what, format(diagnostics).c_str());
  std::fflush(stderr);
  __builtin_trap();
}

// True when `result` holds a value; a failure must explain itself.
template <class T>
bool accepted(const Result<T>& result, const char* stage) {
  if (result.ok()) return true;
  if (result.errors().empty()) finding(stage);
  for (const Diagnostic& d : result.errors()) {
    if (d.message.empty()) finding(stage, result.errors());
    // Loading and analysing judge the input: their refusals are the input's
    // kind (exit 2), never an internal error (exit 3) or a device's.
    if (d.kind != DiagnosticKind::Input) finding("a refusal that is not of kind input", result.errors());
    // A refusal that names a value also says where it stands.
    if (d.pointer && d.location.line == 0) finding("a refusal with a pointer but no line:column", result.errors());
  }
  (void)format(result.errors());  // What the CLI prints.
  return false;
}

}  // namespace phongc::fuzz
