#pragma once
#include <string>
#include <string_view>

namespace phongc::load {

// `text` made safe to print in a diagnostic: control characters escaped
// (\n, \t, \u001b, ...) and bytes that are not valid UTF-8 written as \xNN,
// so a message never carries raw garbage from a hostile file to a terminal.
std::string printable(std::string_view text);

}  // namespace phongc::load
