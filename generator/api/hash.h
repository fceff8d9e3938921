#pragma once
// xxHash (XXH3), the cache's one hash: fast enough to hash the running
// executable at start-up, and stable across runs and machines.
#include <cstdint>
#include <string>
#include <string_view>

namespace phongc::api {

std::string hash_hex(std::string_view bytes);  // 128 bits, as 32 lower-case hex digits.
std::uint64_t checksum(std::string_view bytes);  // 64 bits: an entry's check against truncation and corruption.

}  // namespace phongc::api
