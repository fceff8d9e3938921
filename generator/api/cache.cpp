#include "api/cache.h"

#include <dirent.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <ctime>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <variant>
#include <vector>

#include "api/build_id.h"
#include "api/canonical.h"
#include "api/hash.h"
#include "api/options.h"
#include "common/printable.h"
#include "common/shader_stage.h"
#include "load/read_file.h"
#include "optimise/optimise.h"

namespace phongc::api {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kMagic = "phongc cache entry 2\n";
constexpr std::string_view kSuffix = ".phongc";
constexpr std::string_view kTemporaryInfix = ".tmp.";
constexpr std::size_t kKeyDigits = 32;  // hash_hex's 128 bits.
// What the six characters that end a temporary's name are drawn from (as
// mkstemp draws them, which phongc 1 used).
constexpr std::string_view kRandomCharacters = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
// How much of another key --verbose shows: a planted entry's may be as large
// as the cache allows.
constexpr std::size_t kShownKeyBytes = 80;
constexpr mode_t kWritableByOthers = S_IWGRP | S_IWOTH;
// A temporary lives for the one write of its entry. Its name says which
// process writes it, so one whose writer has died goes at the next scan; one
// this old goes whatever its name says (a writer in another pid namespace
// sharing the directory, whose pid means nothing here, or a temporary of
// phongc's first entry format, which named no writer).
constexpr std::time_t kStaleTemporarySeconds = 60 * 60;

// Why an entry found is not handed out: said by --verbose.
struct Refusal {
  std::string why;
};

// Closes a descriptor when it goes out of scope.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string entry_name(const std::string& key) { return key + std::string(kSuffix); }

std::string system_error(int error) { return std::strerror(error); }

// ---- The entry's bytes ----

void put_u64(std::string& out, std::uint64_t x) {
  for (int i = 0; i < 8; ++i) out += static_cast<char>((x >> (8 * i)) & 0xff);
}

// Reads a u64 at `at`, advancing it; none unless its 8 bytes lie before
// `end` (at most bytes.size()).
std::optional<std::uint64_t> get_u64(std::string_view bytes, std::size_t& at, std::size_t end) {
  if (at > end || end - at < 8) return std::nullopt;
  std::uint64_t x = 0;
  for (int i = 0; i < 8; ++i) x |= std::uint64_t(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
  at += 8;
  return x;
}

std::string serialise(const std::string& key, const CompileResult& r) {
  std::string out(kMagic);
  const std::string spirv(reinterpret_cast<const char*>(r.spirv.data()), r.spirv.size() * sizeof(std::uint32_t));
  for (const std::string* part : {&key, &spirv, &r.glsl, &r.reflection, &r.values_header}) {
    put_u64(out, part->size());
    out += *part;
  }
  put_u64(out, checksum(out));
  return out;
}

// A key read from an entry, as --verbose shows it: printable, and cut short.
std::string shown_key(std::string_view key) {
  if (key.size() <= kShownKeyBytes) return printable(key);
  return printable(key.substr(0, kShownKeyBytes)) + "…";
}

// The outputs `bytes` hold, if they are a whole entry recorded for `key`.
std::variant<CompileResult, Refusal> parse(std::string_view bytes, const std::string& key) {
  if (bytes.size() < kMagic.size() + 8 || bytes.substr(0, kMagic.size()) != kMagic)
    return Refusal{"not a phongc cache entry of this format"};
  // The parts end where the checksum starts: each length and part is read
  // before `end`, whatever the lengths say.
  const std::size_t end = bytes.size() - 8;
  std::size_t sum_at = end;
  if (auto sum = get_u64(bytes, sum_at, bytes.size()); !sum || *sum != checksum(bytes.substr(0, end)))
    return Refusal{"its checksum does not hold (truncated or corrupt)"};
  std::array<std::string, 5> parts;  // The key, then the outputs.
  std::size_t at = kMagic.size();
  for (auto& part : parts) {
    auto size = get_u64(bytes, at, end);
    if (!size || *size > end - at) return Refusal{"its lengths do not add up"};
    part = bytes.substr(at, *size);
    at += *size;
  }
  if (at != end) return Refusal{"its lengths do not add up"};
  // A renamed or copied entry is another build's: the name proves nothing.
  if (parts[0] != key) return Refusal{fmt::format("it is the entry of another key ({})", shown_key(parts[0]))};
  if (parts[1].empty() || parts[1].size() % sizeof(std::uint32_t) != 0)
    return Refusal{"its SPIR-V is not a whole number of words"};
  CompileResult r;
  r.spirv.resize(parts[1].size() / sizeof(std::uint32_t));
  std::copy(parts[1].begin(), parts[1].end(), reinterpret_cast<char*>(r.spirv.data()));
  r.glsl = std::move(parts[2]);
  r.reflection = std::move(parts[3]);
  r.values_header = std::move(parts[4]);
  return r;
}

// ---- What a hit must be ----

bool is_text(const std::string& s) { return !s.empty() && s.find('\0') == std::string::npos; }

// Why `r` is not what a build with `options` writes, if it is not: the
// checksum only proves the bytes are the ones stored, not that they are a
// shader, so every hit is checked as a fresh build's outputs are.
std::optional<Refusal> refusal_of(const CompileResult& r, const CompileOptions& options) {
  const TargetEnv env = build_options(options).target_env;
  if (auto errors = validation_errors(r.spirv, env)) {
    std::string_view first(*errors);
    first = first.substr(0, first.find('\n'));
    first.remove_prefix(std::min(first.size(), first.find_first_not_of(' ')));
    return Refusal{fmt::format("its SPIR-V fails validation for {}: {}", name(env), printable(first))};
  }
  const auto reflection = nlohmann::json::parse(r.reflection, nullptr, /*allow_exceptions=*/false);
  const std::string_view stage = stage_name(shader_stage(options.stage));
  if (!reflection.is_object()) return Refusal{"its reflection is not a JSON object"};
  if (auto s = reflection.find("stage"); s == reflection.end() || !s->is_string() || *s != stage)
    return Refusal{fmt::format("its reflection is not of a {} shader", stage)};
  if (!is_text(r.glsl)) return Refusal{"its GLSL is empty or not text"};
  if (!is_text(r.values_header)) return Refusal{"its values header is empty or not text"};
  return std::nullopt;
}

// Why the file `st` describes cannot be an entry, if it cannot.
std::optional<Refusal> refusal_of(const struct stat& st, std::uintmax_t max_bytes) {
  if (S_ISLNK(st.st_mode)) return Refusal{"the entry is a symbolic link, which is never followed"};
  if (S_ISFIFO(st.st_mode)) return Refusal{"the entry is a FIFO, not a file"};
  if (S_ISDIR(st.st_mode)) return Refusal{"the entry is a directory, not a file"};
  if (!S_ISREG(st.st_mode)) return Refusal{"the entry is a device or socket, not a file"};
  if (st.st_uid != ::geteuid()) return Refusal{fmt::format("the entry belongs to uid {}, not to you", st.st_uid)};
  if (st.st_mode & kWritableByOthers) return Refusal{"the entry is writable by others"};
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    return Refusal{fmt::format("the entry has {} bytes, more than the cache's {}", st.st_size, max_bytes)};
  return std::nullopt;
}

// The bytes of the entry `name`, or why there are none. The file is looked
// at before it is opened (a device is never opened) and again once open (it
// may have been replaced meanwhile); it is opened without following a link
// and without blocking, so a FIFO cannot stall the build.
std::variant<std::string, Refusal> read_entry(int directory, const std::string& name, std::uintmax_t max_bytes,
                                              struct stat& opened) {
  struct stat st;
  if (::fstatat(directory, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0)
    return Refusal{errno == ENOENT ? "no entry" : "cannot look at the entry: " + system_error(errno)};
  if (auto refused = refusal_of(st, max_bytes)) return *refused;
  const Descriptor fd(::openat(directory, name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0) return Refusal{"cannot open the entry: " + system_error(errno)};
  if (::fstat(fd.get(), &opened) != 0) return Refusal{"cannot look at the entry: " + system_error(errno)};
  if (auto refused = refusal_of(opened, max_bytes)) return *refused;
  auto bytes = load::read_file(fd.get(), static_cast<std::size_t>(opened.st_size), name);
  if (!bytes) return Refusal{"cannot read the entry: " + bytes.errors()[0].message};
  // A hit renews the time, so eviction removes the least recently used first.
  ::futimens(fd.get(), nullptr);
  return std::move(*bytes);
}

// Removes the entry `name` if it is still the file `opened` describes: one
// a concurrent build has just stored in its place is left alone.
void remove_if_unchanged(int directory, const std::string& name, const struct stat& opened) {
  struct stat now;
  if (::fstatat(directory, name.c_str(), &now, AT_SYMLINK_NOFOLLOW) == 0 && now.st_dev == opened.st_dev &&
      now.st_ino == opened.st_ino)
    ::unlinkat(directory, name.c_str(), 0);
}

// ---- The directory ----

// `path` without trailing separators, which would make the last component's
// link be followed whatever O_NOFOLLOW says.
std::string without_trailing_separators(const fs::path& path) {
  std::string s = path.string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

// The directory, made when missing and opened without following a link; or,
// when it is not the user's own or cannot be opened, the note saying so.
std::variant<int, CacheNote> open_own_directory(const fs::path& directory) {
  const std::string path = without_trailing_separators(directory);
  const std::string shown = printable(path);
  std::error_code ignored;  // What fails here, the open below explains.
  if (const fs::path parent = fs::path(path).parent_path(); !parent.empty()) fs::create_directories(parent, ignored);
  ::mkdir(path.c_str(), 0755);
  const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    if (struct stat st; ::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode))
      return CacheNote{CacheNote::Kind::Untrusted,
                       fmt::format("the cache directory {} is a symbolic link, so it is not used: whoever can change "
                                   "the link decides which shaders are read; give the directory it names, or use a "
                                   "directory of your own",
                                   shown)};
    return CacheNote{CacheNote::Kind::Unusable,
                     fmt::format("the cache directory {} cannot be used ({}): building without a cache", shown,
                                 system_error(error))};
  }
  struct stat st;
  std::optional<std::string> untrusted;
  if (::fstat(fd, &st) != 0)
    untrusted =
        fmt::format("the cache directory {} cannot be checked ({}), so it is not used", shown, system_error(errno));
  else if (st.st_uid != ::geteuid())
    untrusted = fmt::format(
        "the cache directory {} belongs to uid {}, not to you (uid {}), so it is not used: "
        "whoever can write it decides the bytes of the shaders read from it; use a directory "
        "of your own",
        shown, st.st_uid, ::geteuid());
  else if (st.st_mode & kWritableByOthers)
    untrusted = fmt::format(
        "the cache directory {} is writable by others (mode {:04o}), so it is not used: "
        "whoever can write it decides the bytes of the shaders read from it; run `chmod go-w "
        "{}`, or use a directory of your own",
        shown, st.st_mode & 07777, shown);
  if (!untrusted) return fd;
  ::close(fd);
  return CacheNote{CacheNote::Kind::Untrusted, std::move(*untrusted)};
}

// ---- Writing ----

bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

// ".<key>.tmp.<pid>.<6 random characters>": hidden, not ending in kSuffix
// (no scan counts or evicts it half-written), and naming its writer.
std::string temporary_name(const std::string& key) {
  thread_local std::mt19937 random{std::random_device{}()};
  std::string name = fmt::format(".{}{}{}.", key, kTemporaryInfix, ::getpid());
  for (int i = 0; i < 6; ++i) name += kRandomCharacters[random() % kRandomCharacters.size()];
  return name;
}

// Writes `bytes` to a new temporary in `directory` and renames it to `name`:
// a reader (here or in another process) sees the whole entry or none.
bool write_entry(int directory, const std::string& key, std::string_view bytes) {
  for (int attempt = 0; attempt < 8; ++attempt) {
    const std::string temporary = temporary_name(key);
    // 0644 less the umask: never writable by anyone but the user, whatever
    // the umask, so no one else can rewrite an entry in place.
    const int fd = ::openat(directory, temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC,
                            S_IRUSR | S_IWUSR | S_IRGRP | S_IROTH);
    if (fd < 0 && errno == EEXIST) continue;
    if (fd < 0) return false;
    const bool written = write_all(fd, bytes);
    const bool closed = ::close(fd) == 0;
    if (written && closed && ::renameat(directory, temporary.c_str(), directory, entry_name(key).c_str()) == 0)
      return true;
    ::unlinkat(directory, temporary.c_str(), 0);
    return false;
  }
  return false;
}

// ---- Scanning ----

bool all_of(std::string_view text, std::string_view allowed) {
  return text.find_first_not_of(allowed) == std::string_view::npos;
}

// Whether `name` is a temporary as temporary_name makes it, or as phongc 1
// made it (".<key>.tmp.<6 random characters>"): a cache directory may be one
// other programs use too, and their hidden files are never removed.
bool is_temporary(std::string_view name) {
  static constexpr std::string_view kDigits = "0123456789";
  if (name.size() < 1 + kKeyDigits || name[0] != '.' || !all_of(name.substr(1, kKeyDigits), "0123456789abcdef"))
    return false;
  std::string_view rest = name.substr(1 + kKeyDigits);
  if (!rest.starts_with(kTemporaryInfix)) return false;
  rest.remove_prefix(kTemporaryInfix.size());
  // The writer's pid and a dot: phongc 1's names have none.
  if (const std::size_t dot = rest.find('.');
      dot != std::string_view::npos && dot > 0 && all_of(rest.substr(0, dot), kDigits))
    rest.remove_prefix(dot + 1);
  return rest.size() == 6 && all_of(rest, kRandomCharacters);
}

// Why the temporary `name` is a dead writer's, if it is. Removing a live
// writer's (one in another pid namespace) costs that writer its entry only:
// its rename then fails, and it builds as if there were no cache.
std::optional<std::string> stale(std::string_view name, const struct stat& st) {
  const std::string_view after = name.substr(name.rfind(kTemporaryInfix) + kTemporaryInfix.size());
  pid_t writer = 0;
  const auto [end, error] = std::from_chars(after.data(), after.data() + after.size(), writer);
  if (error == std::errc() && end != after.data() && *end == '.' && writer > 0 && ::kill(writer, 0) != 0 &&
      errno == ESRCH)
    return fmt::format("its writer, process {}, is no longer running", writer);
  if (std::time(nullptr) - st.st_mtim.tv_sec > kStaleTemporarySeconds) return "it is more than an hour old";
  return std::nullopt;
}

bool earlier(const timespec& a, const timespec& b) {
  return a.tv_sec != b.tv_sec ? a.tv_sec < b.tv_sec : a.tv_nsec < b.tv_nsec;
}

}  // namespace

std::optional<std::string> cache_key(const Scene& scene, const CompileOptions& options) {
  const auto& id = build_id();
  if (!id) return std::nullopt;
  // NUL cannot occur in the parts, so no two different triples join to the same text.
  return hash_hex(*id + '\0' + canonical_form(scene) + '\0' + canonical_form(options));
}

ShaderCache::ShaderCache(CacheSettings settings) : settings_(std::move(settings)) {
  auto opened = open_own_directory(settings_.directory);
  if (const int* fd = std::get_if<int>(&opened)) {
    directory_ = *fd;
    // Stores scan too; this one removes stale temporaries in a run of hits only.
    scan();
  } else {
    note(std::get<CacheNote>(opened).kind, std::move(std::get<CacheNote>(opened).text));
  }
}

ShaderCache::~ShaderCache() {
  if (directory_ >= 0) ::close(directory_);
}

ShaderCache::Statistics ShaderCache::statistics() const {
  return {hits_.load(), misses_.load(), refused_.load(), stale_temporaries_removed_.load(), evicted_.load()};
}

void ShaderCache::note(CacheNote::Kind kind, std::string text) const {
  if (settings_.notes) settings_.notes(CacheNote{kind, std::move(text)});
}

void ShaderCache::miss(std::string_view scene, const CompileOptions& options, const std::string& why) const {
  ++misses_;
  note(CacheNote::Kind::Miss,
       fmt::format("cache miss for {} ({}): {}", printable(scene), stage_name(shader_stage(options.stage)), why));
}

std::optional<CompileResult> ShaderCache::lookup(const std::string& key, const CompileOptions& options,
                                                 std::string_view scene) const {
  if (!usable()) return std::nullopt;
  const std::string name = entry_name(key);
  struct stat opened {};
  auto bytes = read_entry(directory_, name, settings_.max_bytes, opened);
  if (auto* refused = std::get_if<Refusal>(&bytes)) {
    // Not counted as refused: nothing was read (the entry is missing, or is
    // not a file, which the build's store renames over).
    miss(scene, options, refused->why);
    return std::nullopt;
  }
  auto parsed = parse(std::get<std::string>(bytes), key);
  std::optional<Refusal> refused = std::get_if<Refusal>(&parsed) ? std::optional(std::get<Refusal>(parsed))
                                                                 : refusal_of(std::get<CompileResult>(parsed), options);
  if (refused) {
    ++refused_;
    remove_if_unchanged(directory_, name, opened);
    miss(scene, options, refused->why + "; removed");
    return std::nullopt;
  }
  ++hits_;
  note(CacheNote::Kind::Hit,
       fmt::format("cache hit for {} ({})", printable(scene), stage_name(shader_stage(options.stage))));
  return std::move(std::get<CompileResult>(parsed));
}

void ShaderCache::store(const std::string& key, const CompileResult& result) {
  if (usable() && write_entry(directory_, key, serialise(key, result))) scan();
}

void ShaderCache::scan() {
  std::lock_guard lock(scanning_);
  // A descriptor of its own: readdir moves its offset.
  const int listing = ::openat(directory_, ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  std::unique_ptr<DIR, int (*)(DIR*)> dir(listing < 0 ? nullptr : ::fdopendir(listing), &::closedir);
  if (!dir) {
    if (listing >= 0) ::close(listing);
    return;
  }
  struct Entry {
    std::string name;
    std::uintmax_t size;
    timespec used;
  };
  std::vector<Entry> entries;
  std::uintmax_t total = 0;
  const std::string shown = printable(without_trailing_separators(settings_.directory));
  while (const dirent* e = ::readdir(dir.get())) {
    const std::string_view name = e->d_name;
    struct stat st;
    // Sized as what the name itself is: a link is never followed, so a link
    // to a large file neither counts as large nor evicts the real entries.
    if (::fstatat(directory_, e->d_name, &st, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISREG(st.st_mode)) continue;
    if (is_temporary(name)) {
      if (auto why = stale(name, st); why && ::unlinkat(directory_, e->d_name, 0) == 0) {
        ++stale_temporaries_removed_;
        note(CacheNote::Kind::Removed,
             fmt::format("removed the stale temporary {}/{}: {}", shown, printable(name), *why));
      }
      continue;
    }
    // Anything else not an entry is someone's own file: neither counted nor removed.
    if (!name.ends_with(kSuffix)) continue;
    entries.push_back({std::string(name), static_cast<std::uintmax_t>(st.st_size), st.st_mtim});
    total += static_cast<std::uintmax_t>(st.st_size);
  }
  if (total <= settings_.max_bytes) return;
  // Down to three quarters, so a full cache is not scanned again at every store.
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return earlier(a.used, b.used); });
  std::uint64_t evicted = 0;
  for (const auto& e : entries) {
    if (total <= settings_.max_bytes / 4 * 3) break;
    if (::unlinkat(directory_, e.name.c_str(), 0) == 0) ++evicted;
    total -= e.size;
  }
  evicted_ += evicted;
  if (evicted > 0)
    note(CacheNote::Kind::Removed, fmt::format("evicted the {} least recently used entries of {} (over {} bytes)",
                                               evicted, shown, settings_.max_bytes));
}

}  // namespace phongc::api
