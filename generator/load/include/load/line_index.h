#pragma once
// Byte offset -> 1-based line:column, so diagnostics can point into the text.
#include <cstddef>
#include <string_view>
#include <vector>

#include "common/diagnostic.h"

namespace phongc::load {

class LineIndex {
 public:
  // "\n", "\r\n" and a lone "\r" each end a line, as editors count them.
  explicit LineIndex(std::string_view text);

  // Columns count bytes, not characters: the position stays exact for any
  // encoding error the text may contain.
  SourceLocation locate(std::size_t offset) const;

 private:
  std::vector<std::size_t> line_starts_;
};

}  // namespace phongc::load
