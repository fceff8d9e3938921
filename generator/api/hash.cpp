#include "api/hash.h"

#include <fmt/format.h>

#include <cstdio>
#include <memory>

// Header-only: nothing of xxHash is left to link, here or in a consumer of phongc::library.
#define XXH_INLINE_ALL
#include <xxhash.h>

namespace phongc::api {

namespace {
std::string hex(XXH128_hash_t h) { return fmt::format("{:016x}{:016x}", h.high64, h.low64); }
}  // namespace

std::string hash_hex(std::string_view bytes) { return hex(XXH3_128bits(bytes.data(), bytes.size())); }

std::optional<std::string> hash_file_hex(const std::filesystem::path& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  std::unique_ptr<XXH3_state_t, XXH_errorcode (*)(XXH3_state_t*)> state(XXH3_createState(), &XXH3_freeState);
  if (!file || !state || XXH3_128bits_reset(state.get()) != XXH_OK) return std::nullopt;
  static thread_local char buffer[1 << 16];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, file.get()))
    if (XXH3_128bits_update(state.get(), buffer, n) != XXH_OK) return std::nullopt;
  if (std::ferror(file.get())) return std::nullopt;
  return hex(XXH3_128bits_digest(state.get()));
}

std::uint64_t checksum(std::string_view bytes) { return XXH3_64bits(bytes.data(), bytes.size()); }

}  // namespace phongc::api
