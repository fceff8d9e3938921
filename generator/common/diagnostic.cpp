#include "common/diagnostic.h"

#include <fmt/format.h>

namespace phongc {

std::string format(const Diagnostic& d) {
  std::string out;
  if (!d.file.empty()) {
    out += d.file;
    if (d.location.line > 0) out += fmt::format(":{}:{}", d.location.line, d.location.column);
    out += ": ";
  }
  out += "error: ";
  if (d.pointer) out += (d.pointer->empty() ? std::string("(root)") : *d.pointer) + ": ";
  out += d.message;
  return out;
}

std::string format(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics) out += format(d) + "\n";
  return out;
}

}  // namespace phongc
