#pragma once
#include <string>
#include <string_view>

namespace phongc {

// `text` made safe to print on one line of a terminal or a log: control
// characters escaped as C writes them (\n, \r, \t, else \x1B), the C1
// controls and Unicode's line separators and bidirectional controls as
// \u009B or \u202E, and bytes that are not valid UTF-8 as \xNN, so a file name, a scene name or a hostile
// file's text can neither start a line of its own nor reach a terminal raw.
// It is idempotent: printable(printable(s)) == printable(s).
std::string printable(std::string_view text);

}  // namespace phongc
