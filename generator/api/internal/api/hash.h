#pragma once
// xxHash (XXH3), the cache's one hash: fast enough to hash the running
// executable at start-up, and stable across runs and machines.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace phongc::api {

std::string hash_hex(std::string_view bytes);  // 128 bits, as 32 lower-case hex digits.
std::uint64_t checksum(std::string_view bytes);
// hash_hex of a file's bytes, read in pieces (the executable is ~11 MB: one
// string of it cost ~40 ms of copies and page faults a process); none when
// it cannot be read.
std::optional<std::string> hash_file_hex(
    const std::filesystem::path& path);  // 64 bits: an entry's check against truncation and corruption.

}  // namespace phongc::api
