// Depfiles that GNU Make and Ninja both read as written. Each reads its own
// dialect of Make's rule syntax, so every byte falls in one of three
// classes, found by feeding each printable character and a tab to GNU Make
// 4.3 and Ninja 1.11 (tests/cli/depfile_roundtrip_test.py does so on every
// run):
//
// - read as itself by both: letters, digits, ! % ( ) + , - . / @ ] _ { } ~
//   and every byte >= 0x80 (a backslash too, before any other of these);
// - escaped the same way for both: space (\ ), '#' (\#), ':' (\:), '$' ($$);
//   a run of N backslashes before a space becomes 2N + 1 of them;
// - read differently by the two, with no spelling both accept: refused,
//   with the reason (see obstacle()).
#include <fmt/format.h>

#include <optional>
#include <string_view>

#include "cli/build.h"
#include "common/printable.h"

namespace phongc::cli {
namespace {

// Where in a rule a path stands: Make reads a target's '%' as a pattern.
enum class Side { Target, Prerequisite };

std::string at(std::string_view path, std::size_t i, std::string_view why) {
  return fmt::format("'{}' (byte {}) {}", printable(path.substr(i, 1)), i + 1, why);
}

// Why `path` cannot be spelled for both readers, or nothing.
std::optional<std::string> obstacle(std::string_view path, Side side) {
  if (path.empty()) return "an empty path names nothing";
  if (path[0] == '~') return at(path, 0, "at the start is a home directory to Make");
  // Make's ar_name(): the first '(', not the first byte, and a ')' at the end
  // with a member between them. "(b)" and "a()" are plain names to Make (the
  // round-trip test reads both back), so only NAME(MEMBER) is refused, named
  // and located by that '(' like every other refusal.
  if (const auto open = path.find('(');
      path.back() == ')' && open != std::string_view::npos && open > 0 && open + 2 < path.size())
    return at(path, open, "with ')' at the end makes NAME(MEMBER), an archive member to Make");
  if (path.back() == '\\') return at(path, path.size() - 1, "at the end continues the line for Make");
  // Ninja keeps the backslash of "\:" before white space or the end of the
  // line, which is where a prerequisite's last byte stands (a target is
  // followed by the rule's ':' instead).
  if (side == Side::Prerequisite && path.back() == ':')
    return at(path, path.size() - 1, "at the end of a prerequisite is read as \\: by Ninja");
  for (std::size_t i = 0; i < path.size(); ++i) {
    const auto c = static_cast<unsigned char>(path[i]);
    if (c == '\n' || c == '\r') return at(path, i, "ends the rule");
    if (c < 0x20 || c == 0x7f) return at(path, i, "ends the name for Ninja");
    switch (c) {
      case '"':
      case '\'':
      case '`':
      case '&':
      case '<':
      case '>':
      case '^': return at(path, i, "ends the name for Ninja");
      case ';': return at(path, i, "starts a recipe for Make and ends the name for Ninja");
      case '|': return at(path, i, "starts order-only prerequisites for Make, and Ninja reads no escape of it");
      case '=': return at(path, i, "makes the line a variable assignment for Make");
      case '*':
      case '?': return at(path, i, "is a wildcard to Make, and Ninja reads no escape of it");
      case '[':
        if (path.find(']', i) != std::string_view::npos)
          return at(path, i, "opens a wildcard bracket to Make, and Ninja reads no escape of it");
        break;
      case '%':
        if (side == Side::Target)
          return at(path, i,
                    "in a target makes a pattern rule for Make, and Ninja reads no "
                    "escape of it");
        break;
      case '\\':
        if (const char next = path[i + 1]; next == '#' || next == ':' || next == '$')
          return at(path, i, fmt::format("before '{}' is read differently by Make and Ninja", next));
        break;
      default: break;
    }
  }
  return std::nullopt;
}

// `path`, which obstacle() accepted, in the syntax both read.
std::string escaped(std::string_view path) {
  std::string out;
  std::size_t backslashes = 0;  // The run just written, doubled before a space.
  for (char c : path) {
    if (c == ' ') out.append(backslashes, '\\');
    if (c == ' ' || c == '#' || c == ':') out += '\\';
    if (c == '$') out += '$';
    out += c;
    backslashes = c == '\\' ? backslashes + 1 : 0;
  }
  return out;
}

}  // namespace

Result<std::string> depfile_text(const std::vector<std::filesystem::path>& targets,
                                 const std::vector<std::filesystem::path>& prerequisites) {
  std::vector<std::string> words[2];
  std::vector<Diagnostic> errors;
  for (const Side side : {Side::Target, Side::Prerequisite})
    for (const auto& path : side == Side::Target ? targets : prerequisites) {
      const std::string text = path.string();
      if (auto why = obstacle(text, side)) errors.push_back(make<diag::UnwritableDepfilePath>(printable(text), *why));
      else words[static_cast<int>(side)].push_back(escaped(text));
    }
  if (!errors.empty()) return errors;
  // No prerequisite (a scene from stdin) still makes a valid rule: `target:`.
  const std::string separator = words[1].empty() ? ":" : ": ";
  return fmt::format("{}{}{}\n", fmt::join(words[0], " "), separator, fmt::join(words[1], " "));
}

}  // namespace phongc::cli
