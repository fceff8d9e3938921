#pragma once
// Names phongc writes into C++ headers (the --embed array, the values
// header's namespace): each must declare cleanly at global scope after
// `#include <cstdint>`, in C++17 and later.
#include <optional>
#include <string>
#include <string_view>

namespace phongc {

// Why `name`, as given by a user, cannot be declared at global scope, or
// nothing when it can: not an identifier, a keyword or alternative token,
// an identifier the standard reserves (a leading '_' at global scope,
// '_' + capital or "__" anywhere), `std`, `posix`, `main`, the GNU modes'
// `linux` and `unix`, or a name <cstdint> declares there (uint32_t,
// INT8_MAX, INT8_WIDTH, ...).
std::optional<std::string> identifier_refusal(std::string_view name);

// `text` (a file's stem, a scene name) made into a name identifier_refusal
// accepts: each character outside [A-Za-z0-9_] becomes '_', runs of '_'
// become one and leading ones go; `prefix` goes first when that leaves
// nothing or a leading digit, and '_' last when it leaves a keyword or
// another refused name. Plain names pass unchanged: studio_frag_spv.
std::string identifier_from(std::string_view text, std::string_view prefix);

}  // namespace phongc
