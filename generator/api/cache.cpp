#include "api/cache.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <vector>

#include "api/build_id.h"
#include "api/canonical.h"
#include "api/hash.h"
#include "load/read_file.h"

namespace phongc::api {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kMagic = "phongc cache entry 1\n";
constexpr std::string_view kSuffix = ".phongc";

void put_u64(std::string& out, std::uint64_t x) {
  for (int i = 0; i < 8; ++i) out += static_cast<char>((x >> (8 * i)) & 0xff);
}

// Reads a u64 at `at`, advancing it; none past the end.
std::optional<std::uint64_t> get_u64(std::string_view bytes, std::size_t& at) {
  if (bytes.size() - at < 8) return std::nullopt;
  std::uint64_t x = 0;
  for (int i = 0; i < 8; ++i) x |= std::uint64_t(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
  at += 8;
  return x;
}

std::string serialise(const CompileResult& r) {
  std::string out(kMagic);
  const std::string spirv(reinterpret_cast<const char*>(r.spirv.data()), r.spirv.size() * sizeof(std::uint32_t));
  for (const std::string* part : {&spirv, &r.glsl, &r.reflection, &r.values_header}) {
    put_u64(out, part->size());
    out += *part;
  }
  put_u64(out, checksum(out));
  return out;
}

std::optional<CompileResult> parse(std::string_view bytes) {
  if (bytes.size() < kMagic.size() + 8 || bytes.substr(0, kMagic.size()) != kMagic) return std::nullopt;
  std::size_t end = bytes.size() - 8;
  if (auto sum = get_u64(bytes, end); !sum || *sum != checksum(bytes.substr(0, bytes.size() - 8)))
    return std::nullopt;
  std::array<std::string, 4> parts;
  std::size_t at = kMagic.size();
  for (auto& part : parts) {
    auto size = get_u64(bytes, at);
    if (!size || *size > bytes.size() - 8 - at) return std::nullopt;
    part = bytes.substr(at, *size);
    at += *size;
  }
  if (at != bytes.size() - 8 || parts[0].empty() || parts[0].size() % sizeof(std::uint32_t) != 0) return std::nullopt;
  CompileResult r;
  r.spirv.resize(parts[0].size() / sizeof(std::uint32_t));
  std::copy(parts[0].begin(), parts[0].end(), reinterpret_cast<char*>(r.spirv.data()));
  r.glsl = std::move(parts[1]);
  r.reflection = std::move(parts[2]);
  r.values_header = std::move(parts[3]);
  return r;
}

bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace

std::optional<std::string> cache_key(const Scene& scene, const CompileOptions& options) {
  const auto& id = build_id();
  if (!id) return std::nullopt;
  // NUL cannot occur in the parts, so no two different triples join to the same text.
  return hash_hex(*id + '\0' + canonical_form(scene) + '\0' + canonical_form(options));
}

std::optional<CompileResult> ShaderCache::lookup(const std::string& key) const {
  const fs::path path = settings_.directory / (key + std::string(kSuffix));
  auto bytes = load::read_file(path, settings_.max_bytes);
  if (!bytes) return std::nullopt;
  auto result = parse(*bytes);
  // Touched, so eviction removes the least recently used first.
  if (result) ::utimensat(AT_FDCWD, path.c_str(), nullptr, 0);
  return result;
}

void ShaderCache::store(const std::string& key, const CompileResult& result) {
  std::error_code ec;
  fs::create_directories(settings_.directory, ec);
  // A temporary beside the entry, renamed over it: a reader (here or in
  // another process) sees the whole entry or none. Its name does not end in
  // kSuffix, so no scan counts or evicts it half-written.
  std::string temporary = (settings_.directory / ("." + key + ".tmp.XXXXXX")).string();
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) return;
  const bool written = write_all(fd, serialise(result));
  const mode_t mask = ::umask(0);
  ::umask(mask);
  const bool closed = ::fchmod(fd, 0666 & ~mask) == 0 && ::close(fd) == 0;
  if (!written || !closed ||
      std::rename(temporary.c_str(), (settings_.directory / (key + std::string(kSuffix))).c_str()) != 0) {
    ::unlink(temporary.c_str());
    return;
  }
  evict();
}

void ShaderCache::evict() {
  std::lock_guard lock(eviction_);
  struct Entry {
    fs::path path;
    std::uintmax_t size;
    fs::file_time_type used;
  };
  std::vector<Entry> entries;
  std::uintmax_t total = 0;
  std::error_code ec;
  for (fs::directory_iterator it(settings_.directory, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path& p = it->path();
    if (p.extension() != kSuffix) continue;
    std::error_code size_ec, time_ec;
    const auto size = it->file_size(size_ec);
    const auto used = it->last_write_time(time_ec);
    if (size_ec || time_ec) continue;  // Removed by another process meanwhile.
    entries.push_back({p, size, used});
    total += size;
  }
  if (total <= settings_.max_bytes) return;
  // Down to three quarters, so a full cache is not scanned again at every store.
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.used < b.used; });
  for (const auto& e : entries) {
    if (total <= settings_.max_bytes / 4 * 3) break;
    fs::remove(e.path, ec);
    total -= e.size;
  }
}

}  // namespace phongc::api
