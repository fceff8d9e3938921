#include "api/hash.h"

#include <fmt/format.h>

// Header-only: nothing of xxHash is left to link, here or in a consumer of phongc::library.
#define XXH_INLINE_ALL
#include <xxhash.h>

namespace phongc::api {

std::string hash_hex(std::string_view bytes) {
  const XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
  return fmt::format("{:016x}{:016x}", h.high64, h.low64);
}

std::uint64_t checksum(std::string_view bytes) { return XXH3_64bits(bytes.data(), bytes.size()); }

}  // namespace phongc::api
