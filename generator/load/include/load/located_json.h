#pragma once
// A JSON document that remembers where each value and key was written.
// nlohmann's DOM keeps no positions, so the text is parsed with its SAX
// interface and the offsets are recorded beside the DOM, keyed by pointer.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/diagnostic.h"

namespace phongc::load {

// Deeper documents are rejected rather than built, so hostile input cannot
// exhaust the stack of anything that later walks the DOM recursively.
inline constexpr std::size_t kMaxDepth = 64;

// An error before it is given a file name and line:column.
struct LocatedError {
  std::size_t offset = 0;  // 0-based byte offset into the text.
  Diagnostic diagnostic;   // Its pointer is absent for syntax errors.
};

struct LocatedJson {
  nlohmann::json root;
  // Keyed by RFC 6901 pointer: the offset of a value's first byte, and for
  // object members the offset of the key's opening quote.
  std::unordered_map<std::string, std::size_t> value_offsets;
  std::unordered_map<std::string, std::size_t> key_offsets;
  // Syntax errors and duplicate keys, in document order.
  std::vector<LocatedError> errors;
  // False when the text is not JSON; `root` is then partial and unusable.
  bool complete = false;
};

LocatedJson parse_located(std::string_view text);

std::string pointer_child(const std::string& pointer, std::string_view key);
std::string pointer_child(const std::string& pointer, std::size_t index);

}  // namespace phongc::load
