#include "common/cpp_identifier.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <vector>

namespace phongc {
namespace {

// C++20's keywords and alternative tokens ([lex.key], [lex.digraph]).
constexpr std::array<std::string_view, 99> kKeywords{
    "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch", "char",
    "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr", "constinit",
    "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete", "do", "double",
    "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if",
    "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq", "nullptr", "operator", "or",
    "or_eq", "private", "protected", "public", "register", "reinterpret_cast", "requires", "return", "short", "signed",
    "sizeof", "static", "static_assert", "static_cast", "struct", "switch", "template", "this", "thread_local", "throw",
    "true", "try", "typedef", "typeid", "typename", "union", "unsigned", "using", "virtual", "void", "volatile",
    "wchar_t", "while", "xor", "xor_eq",
    // Not keywords, but a global variable of these names is ill-formed or
    // reserved (the namespaces std and posix, and main), or a macro GCC and
    // Clang define in their default GNU modes (linux, unix).
    "std", "posix", "main", "linux", "unix"};

// What <cstdint> (with <stdint.h>, which it includes) declares at global
// scope: int8_t ... uintptr_t and their limit, width and constant macros.
const std::vector<std::string>& cstdint_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    auto add = [&](const std::string& type) {  // "uint_least8": the type and its macros.
      out.push_back(type + "_t");
      std::string macro = type;
      for (char& c : macro) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      for (const char* suffix : {"_MIN", "_MAX", "_WIDTH", "_C"}) out.push_back(macro + suffix);
    };
    for (const char* sign : {"", "u"}) {
      for (const char* kind : {"", "_least", "_fast"})
        for (const char* width : {"8", "16", "32", "64"}) add(fmt::format("{}int{}{}", sign, kind, width));
      for (const char* width : {"max", "ptr"}) add(fmt::format("{}int{}", sign, width));
    }
    for (const char* limit : {"PTRDIFF", "SIZE", "SIG_ATOMIC", "WCHAR", "WINT"})
      for (const char* suffix : {"_MIN", "_MAX", "_WIDTH"}) out.push_back(std::string(limit) + suffix);
    return out;
  }();
  return names;
}

bool from_cstdint(std::string_view name) {
  const auto& names = cstdint_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool identifier_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

bool is_keyword_or_taken(std::string_view name) {
  return std::find(kKeywords.begin(), kKeywords.end(), name) != kKeywords.end() || from_cstdint(name);
}

}  // namespace

std::optional<std::string> identifier_refusal(std::string_view name) {
  if (name.empty() || (name[0] >= '0' && name[0] <= '9') || !std::all_of(name.begin(), name.end(), identifier_char))
    return "is not an identifier";
  if (name.find("__") != std::string_view::npos) return "is reserved: it contains \"__\"";
  if (name[0] == '_') return "is reserved at global scope: it starts with '_'";
  if (std::find(kKeywords.begin(), kKeywords.end(), name) != kKeywords.end())
    return "is a C++ keyword or a name taken at global scope";
  if (from_cstdint(name)) return "is declared at global scope by <cstdint>";
  return std::nullopt;
}

std::string identifier_from(std::string_view text, std::string_view prefix) {
  std::string id;
  for (char c : text) {
    const char mapped = identifier_char(c) ? c : '_';
    if (mapped == '_' && (id.empty() || id.back() == '_')) continue;
    id += mapped;
  }
  if (id.empty() || (id[0] >= '0' && id[0] <= '9')) id.insert(0, prefix);
  if (is_keyword_or_taken(id)) id += '_';
  return id;
}

}  // namespace phongc
