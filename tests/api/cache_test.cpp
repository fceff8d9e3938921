// The content-addressed cache: a hit gives the stored bytes without
// building, any change of value or option misses, and entries survive
// concurrent writers, corruption and eviction. And what someone else may
// plant in a cache never reaches an output: swapped entries, junk behind a
// right checksum, a FIFO, a link or a directory in an entry's place, a
// directory that is not the user's own, dead writers' temporaries and links
// to huge files.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <phongc/phongc.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <mutex>
#include <thread>

#include "api/cache.h"
#include "api/hash.h"
#include "example.h"
#include "load/load.h"
#include "load/read_file.h"

namespace {

namespace fs = std::filesystem;
using phongc::CacheNote;
using phongc::CacheSettings;
using phongc::CompileOptions;
using phongc::Compiler;
using phongc::CompileResult;
using phongc::SceneSource;
using phongc::api_test::example;

class Cache : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("phongc_cache_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::vector<fs::path> entries() const {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path());
    return out;
  }
  static std::string key(const std::string& scene_text, const CompileOptions& options = {}) {
    auto scene = phongc::load_scene(scene_text, "scene.json");
    EXPECT_TRUE(scene.ok()) << scene_text;
    return scene ? phongc::api::cache_key(*scene, options).value() : "";
  }
  static CompileResult uncached(const SceneSource& scene, const CompileOptions& options = {}) {
    return Compiler().build(scene, options);
  }
  // The entry a build of the example `name` with `options` is stored in.
  fs::path entry_of(const std::string& name, const CompileOptions& options = {}) const {
    return dir_ / (key(phongc::load::read_file(example(name), 1 << 20).value(), options) + ".phongc");
  }
  // Settings whose notes are kept in notes_ (from any thread).
  CacheSettings noted(const fs::path& directory, std::uintmax_t max_bytes = CacheSettings{}.max_bytes) {
    return {directory, max_bytes, [this](const CacheNote& note) {
              std::lock_guard lock(notes_mutex_);
              notes_.push_back(note);
            }};
  }
  // The notes of `kind` so far, one a line, and forgets every note.
  std::string take_notes(CacheNote::Kind kind) {
    std::lock_guard lock(notes_mutex_);
    std::string out;
    for (const auto& n : notes_)
      if (n.kind == kind) out += n.text + "\n";
    notes_.clear();
    return out;
  }
  // Plants `outputs` as the entry of `key`, written as phongc writes one:
  // its checksum and its key are right, whatever the outputs are.
  void plant(const std::string& key, const CompileResult& outputs) {
    phongc::api::ShaderCache(CacheSettings{dir_}).store(key, outputs);
  }
  static std::string read(const fs::path& path) { return phongc::load::read_file(path, 1 << 24).value(); }
  // A file `name` in the cache directory, last written `age` ago.
  fs::path aged(const std::string& name, std::chrono::hours age) const {
    const fs::path p = dir_ / name;
    std::ofstream(p) << "half an entry";
    fs::last_write_time(p, fs::file_time_type::clock::now() - age);
    return p;
  }

  fs::path dir_;
  std::mutex notes_mutex_;
  std::vector<CacheNote> notes_;
};

void expect_same_outputs(const CompileResult& got, const CompileResult& expected) {
  EXPECT_TRUE(got.ok()) << got.diagnostics_text();
  EXPECT_EQ(got.spirv, expected.spirv);
  EXPECT_EQ(got.glsl, expected.glsl);
  EXPECT_EQ(got.reflection, expected.reflection);
  EXPECT_EQ(got.values_header, expected.values_header);
}

TEST_F(Cache, AHitGivesTheStoredBytesWithoutBuilding) {
  const SceneSource studio = SceneSource::file(example("studio"));
  const CompileResult first = Compiler(CacheSettings{dir_}).build(studio);
  ASSERT_TRUE(first.ok()) << first.diagnostics_text();
  ASSERT_EQ(entries().size(), 1u);
  const CompileResult hit = Compiler(CacheSettings{dir_}).build(studio);
  EXPECT_EQ(hit.spirv, uncached(studio).spirv);
  EXPECT_EQ(hit.glsl, first.glsl);
  EXPECT_EQ(hit.reflection, first.reflection);
  EXPECT_EQ(hit.values_header, first.values_header);
  // Another scene's outputs, stored under this one's key by the cache
  // itself (only the user can write the directory), come back as stored:
  // the hit did not build.
  const CompileResult textured = uncached(SceneSource::file(example("textured")));
  ASSERT_NE(textured.spirv, first.spirv);
  plant(entry_of("studio").stem().string(), textured);
  expect_same_outputs(Compiler(CacheSettings{dir_}).build(studio), textured);
}

TEST_F(Cache, TheKeyIsTheValuesNotTheirSpelling) {
  const std::string scene =
      R"({"name": "k", "camera": [0, 0, 5],
          "material": {"diffuse": [0.7, 0.6, 0.5], "specular": 0.5, "shininess": 32},
          "point_lights": [{"position": [2, 2, 2], "diffuse": [4, 4, 4], "specular": [2, 2, 2]}]})";
  const std::string respelled =
      "{\"point_lights\":[{\"specular\":[2.0,2,2e0],\"diffuse\":[4,4,4],\"position\":[2,2,2]}],\n\n"
      "  \"camera\":[0.0,0,5], \"material\":{\"shininess\":3.2e1,\"specular\":0.50,\"diffuse\":[0.7,0.6,0.5]},"
      "\"name\":\"k\"}";
  EXPECT_EQ(key(scene), key(respelled));
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = scene;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  for (const auto& changed : {replaced("0.7", "0.7000000000000001"), replaced("\"k\"", "\"l\""), replaced("32}", "33}"),
                              replaced("[2, 2, 2], \"diffuse\"", "[2, 2, -2], \"diffuse\""),
                              replaced("\"specular\": 0.5", "\"specular\": [0.5, 0.5, 0.5]"),
                              replaced("{\"name\"", "{\"precision\": \"fp16\", \"name\""),
                              replaced("{\"name\"", "{\"runtime\": true, \"name\"")})
    EXPECT_NE(key(changed), key(scene)) << changed;
  const std::vector<CompileOptions> options = [] {
    std::vector<CompileOptions> o(9);
    o[0].stage = phongc::Stage::Vertex;
    o[1].target_env = CompileOptions::TargetEnv::Vulkan1_2;
    o[2].optimisation = CompileOptions::Optimisation::Size;
    o[3].precision = CompileOptions::Precision::Fp64;
    o[4].power = CompileOptions::Power::Stable;
    o[5].normalize = CompileOptions::Normalize::Plain;
    o[6].sum = CompileOptions::Sum::Compensated;
    o[7].uber = true;
    o[8].uber_point = 31;
    return o;
  }();
  for (std::size_t i = 0; i < options.size(); ++i) EXPECT_NE(key(scene, options[i]), key(scene)) << i;
}

TEST_F(Cache, ACorruptOrTruncatedEntryIsAMiss) {
  const SceneSource studio = SceneSource::file(example("studio"));
  const CompileResult expected = uncached(studio);
  ASSERT_TRUE(Compiler(CacheSettings{dir_}).build(studio).ok());
  const fs::path entry = entries().at(0);
  const std::string good = phongc::load::read_file(entry, 1 << 20).value();
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 1;
  for (const std::string& bad : {good.substr(0, good.size() / 2), flipped, std::string()}) {
    std::ofstream(entry, std::ios::binary | std::ios::trunc) << bad;
    const CompileResult r = Compiler(CacheSettings{dir_}).build(studio);
    ASSERT_TRUE(r.ok()) << r.diagnostics_text();
    EXPECT_EQ(r.spirv, expected.spirv);
    EXPECT_EQ(phongc::load::read_file(entry, 1 << 20).value(), good);  // Rebuilt and stored again.
  }
}

TEST_F(Cache, ConcurrentWritersShareOneEntry) {
  const SceneSource studio = SceneSource::file(example("studio"));
  const CompileResult expected = uncached(studio);
  std::vector<CompileResult> results(4);
  {
    std::vector<std::jthread> writers;
    for (auto& r : results) writers.emplace_back([&] { r = Compiler(CacheSettings{dir_}).build(studio); });
  }
  for (const auto& r : results) EXPECT_EQ(r.spirv, expected.spirv) << r.diagnostics_text();
  ASSERT_EQ(entries().size(), 1u);  // No temporary left behind.
  EXPECT_EQ(entries()[0].extension(), ".phongc");
  EXPECT_EQ(Compiler(CacheSettings{dir_}).build(studio).spirv, expected.spirv);
}

TEST_F(Cache, TheLeastRecentlyUsedGoFirstWhenOverTheLimit) {
  CompileOptions vertex;
  vertex.stage = phongc::Stage::Vertex;
  const std::pair<SceneSource, CompileOptions> builds[] = {{SceneSource::file(example("studio")), {}},
                                                           {SceneSource::file(example("textured")), {}},
                                                           {SceneSource::file(example("textured")), vertex}};
  std::vector<fs::path> entry;  // Each build's entry, found as the one file it adds.
  std::vector<std::uintmax_t> size;
  {
    const fs::path sizes = dir_ / "sizes";
    for (const auto& [scene, options] : builds) {
      auto before = fs::exists(sizes) ? std::distance(fs::directory_iterator(sizes), {}) : 0;
      ASSERT_TRUE(Compiler(CacheSettings{sizes}).build(scene, options).ok());
      ASSERT_EQ(std::distance(fs::directory_iterator(sizes), {}), before + 1);
      fs::path added;
      for (const auto& e : fs::directory_iterator(sizes))
        if (std::find(entry.begin(), entry.end(), dir_ / e.path().filename()) == entry.end()) added = e.path();
      entry.push_back(dir_ / added.filename());
      size.push_back(fs::file_size(added));
    }
    fs::remove_all(sizes);
  }
  // Room for all but the second: storing the third evicts down to three
  // quarters of the limit, the least recently used first.
  const std::uintmax_t limit = (size[0] + size[2]) * 4 / 3 + 16;  // + rounding.
  ASSERT_GT(size[0] + size[1] + size[2], limit);
  const Compiler compiler(CacheSettings{dir_, limit});
  auto build = [&](std::size_t i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // Distinct modification times.
    ASSERT_TRUE(compiler.build(builds[i].first, builds[i].second).ok());
  };
  build(0);
  build(1);
  build(0);  // A hit: the first is now used more recently than the second.
  EXPECT_TRUE(fs::exists(entry[0]) && fs::exists(entry[1]));
  build(2);
  EXPECT_TRUE(fs::exists(entry[0]));
  EXPECT_FALSE(fs::exists(entry[1]));
  EXPECT_TRUE(fs::exists(entry[2]));
}

TEST_F(Cache, AnUnusableDirectoryOnlyMeansNoCaching) {
  std::ofstream(dir_.string()) << "a file, not a directory";
  const CompileResult r = Compiler(noted(dir_)).build(SceneSource::file(example("studio")));
  EXPECT_TRUE(r.ok()) << r.diagnostics_text();
  EXPECT_TRUE(fs::is_regular_file(dir_));
  EXPECT_NE(take_notes(CacheNote::Kind::Unusable).find(dir_.string()), std::string::npos);
  fs::remove(dir_);
}

TEST_F(Cache, SwappedEntriesAreMisses) {
  const SceneSource studio = SceneSource::file(example("studio"));
  const SceneSource textured = SceneSource::file(example("textured"));
  const CompileResult expected[] = {uncached(studio), uncached(textured)};
  ASSERT_TRUE(Compiler(CacheSettings{dir_}).build(studio).ok());
  ASSERT_TRUE(Compiler(CacheSettings{dir_}).build(textured).ok());
  const fs::path a = entry_of("studio"), b = entry_of("textured");
  const std::string good_a = read(a), good_b = read(b);
  fs::rename(a, dir_ / "swap");
  fs::rename(b, a);
  fs::rename(dir_ / "swap", b);
  const Compiler compiler(noted(dir_));
  expect_same_outputs(compiler.build(studio), expected[0]);
  expect_same_outputs(compiler.build(textured), expected[1]);
  const std::string misses = take_notes(CacheNote::Kind::Miss);
  EXPECT_NE(misses.find("cache miss for " + example("studio") + " (frag): it is the entry of another key"),
            std::string::npos)
      << misses;
  // Each replaced by the build's own.
  EXPECT_EQ(read(a), good_a);
  EXPECT_EQ(read(b), good_b);
}

TEST_F(Cache, JunkBehindARightChecksumIsAMissAndIsReplaced) {
  const SceneSource studio = SceneSource::file(example("studio"));
  const CompileResult expected = uncached(studio);
  ASSERT_TRUE(Compiler(CacheSettings{dir_}).build(studio).ok());
  const fs::path entry = entry_of("studio");
  const std::string good = read(entry);
  CompileOptions vertex;
  vertex.stage = phongc::Stage::Vertex;
  auto altered = [&](auto change) {
    CompileResult r = expected;
    change(r);
    return r;
  };
  const std::pair<CompileResult, const char*> attacks[] = {
      {altered([](CompileResult& r) {
         const std::string text = "not a shader at all!";  // 20 bytes: five whole words.
         r.spirv.assign(text.size() / 4, 0);
         std::copy(text.begin(), text.end(), reinterpret_cast<char*>(r.spirv.data()));
       }),
       "its SPIR-V fails validation for vulkan1.1"},
      {altered([](CompileResult& r) { r.spirv.resize(r.spirv.size() - 1); }), "its SPIR-V fails validation"},
      {altered([](CompileResult& r) { r.reflection = "{\"stage\": \"frag\""; }), "its reflection is not a JSON object"},
      {altered([&](CompileResult& r) { r = uncached(studio, vertex); }), "its reflection is not of a frag shader"},
      {altered([](CompileResult& r) { r.values_header.clear(); }), "its values header is empty"},
      {altered([](CompileResult& r) { r.glsl = std::string("#version 450\0", 13); }), "its GLSL is empty or not text"},
  };
  const phongc::api::ShaderCache direct(CacheSettings{dir_});
  for (const auto& [planted, why] : attacks) {
    plant(entry.stem().string(), planted);
    EXPECT_FALSE(direct.lookup(entry.stem().string(), {}, "studio.json")) << why;
    plant(entry.stem().string(), planted);
    expect_same_outputs(Compiler(noted(dir_)).build(studio), expected);
    const std::string misses = take_notes(CacheNote::Kind::Miss);
    EXPECT_NE(misses.find(why), std::string::npos) << misses;
    EXPECT_NE(misses.find("; removed"), std::string::npos) << misses;
    EXPECT_EQ(read(entry), good) << why;  // Replaced by the build's own.
  }
  EXPECT_EQ(direct.statistics().refused, std::size(attacks));
  EXPECT_EQ(direct.statistics().hits, 0u);
}

// Entries whose checksum holds but whose lengths run onto or past it: each
// a miss, read without a byte outside the entry.
TEST_F(Cache, LengthsReachingTheChecksumAreMisses) {
  const std::string magic = "phongc cache entry 2\n";  // The cache's format, as cache.cpp writes it.
  const auto u64 = [](std::uint64_t x) {
    std::string out;
    for (int i = 0; i < 8; ++i) out += static_cast<char>((x >> (8 * i)) & 0xff);
    return out;
  };
  const auto sealed = [&u64](const std::string& body) { return body + u64(phongc::api::checksum(body)); };
  const std::string key(32, 'a');
  std::string four_parts = magic;  // The key and three outputs; the fifth length would be the checksum.
  for (const std::string& part : {key, std::string(8, 's'), std::string("glsl"), std::string("{}")})
    four_parts += u64(part.size()) + part;
  const std::string planted[] = {
      sealed(magic + u64(0)),                             // The key's length, then the checksum.
      sealed(magic + u64(3) + "abc"),                     // A key, then the checksum as the next length.
      sealed(magic + u64(32) + key),                      // The right key alone.
      sealed(four_parts),                                 // One output short.
      sealed(four_parts + "\x01\x02\x03\x04"),            // Half a length before the checksum.
      sealed(magic + u64(~std::uint64_t{0}) + "abc"),     // A length past any entry.
      sealed(magic + u64(std::uint64_t{1} << 63) + key),  // One that wraps when added.
  };
  fs::create_directories(dir_);
  const phongc::api::ShaderCache cache(noted(dir_));
  for (const std::string& bytes : planted) {
    std::ofstream(dir_ / (key + ".phongc"), std::ios::binary | std::ios::trunc) << bytes;
    EXPECT_FALSE(cache.lookup(key, {}, "studio.json"));
    const std::string misses = take_notes(CacheNote::Kind::Miss);
    EXPECT_NE(misses.find("its lengths do not add up"), std::string::npos) << misses;
  }
}

TEST_F(Cache, AnotherKeyIsShownCutShort) {
  // Another entry's key may be as large as an entry: --verbose shows its
  // start. (This one is short enough to name a file, so plant() can store it.)
  const std::string key = entry_of("studio").stem().string();
  const std::string planted_key(200, 'k');
  plant(planted_key, uncached(SceneSource::file(example("studio"))));
  fs::rename(dir_ / (planted_key + ".phongc"), dir_ / (key + ".phongc"));
  EXPECT_FALSE(phongc::api::ShaderCache(noted(dir_)).lookup(key, {}, "studio.json"));
  const std::string misses = take_notes(CacheNote::Kind::Miss);
  EXPECT_NE(misses.find("it is the entry of another key (" + std::string(80, 'k') + "…)"), std::string::npos)
      << misses.substr(0, 200);
  EXPECT_EQ(misses.find(std::string(81, 'k')), std::string::npos) << misses;
}

TEST_F(Cache, AFifoALinkOrADirectoryInAnEntrysPlaceIsAMiss) {
  const SceneSource studio = SceneSource::file(example("studio"));
  const CompileResult expected = uncached(studio);
  const fs::path entry = entry_of("studio");
  // A link to a well-formed entry with the right key and another scene's
  // outputs: followed, it would be a hit with the wrong bytes.
  const fs::path elsewhere = dir_ / "elsewhere";
  phongc::api::ShaderCache(CacheSettings{elsewhere})
      .store(entry.stem().string(), uncached(SceneSource::file(example("textured"))));
  const std::string target = read(elsewhere / entry.filename());
  struct Attack {
    std::function<void()> plant;
    const char* why;
    bool replaced;  // By the build's own entry (a store cannot rename over a directory).
  };
  const Attack attacks[] = {
      {[&] { ASSERT_EQ(::mkfifo(entry.c_str(), 0600), 0); }, "the entry is a FIFO", true},
      {[&] { fs::create_symlink(elsewhere / entry.filename(), entry); }, "the entry is a symbolic link", true},
      {[&] { fs::create_directory(entry); }, "the entry is a directory", false},
  };
  for (const auto& attack : attacks) {
    fs::remove_all(entry);
    attack.plant();
    // Returns at once: a FIFO with no writer would block a reader forever.
    auto build = std::async(std::launch::async, [&] { return Compiler(noted(dir_)).build(studio); });
    if (build.wait_for(std::chrono::seconds(20)) == std::future_status::timeout) {
      ADD_FAILURE() << "the build blocked on " << attack.why;
      ::close(::open(entry.c_str(), O_WRONLY | O_NONBLOCK));  // A writer come and gone: the reader sees the end.
    }
    expect_same_outputs(build.get(), expected);
    EXPECT_NE(take_notes(CacheNote::Kind::Miss).find(attack.why), std::string::npos) << attack.why;
    EXPECT_EQ(fs::is_regular_file(fs::symlink_status(entry)), attack.replaced) << attack.why;
    if (attack.replaced) {
      expect_same_outputs(Compiler(noted(dir_)).build(studio), expected);
      EXPECT_NE(take_notes(CacheNote::Kind::Hit), "") << attack.why;
    }
  }
  EXPECT_EQ(read(elsewhere / entry.filename()), target);  // The link's target neither read as a hit nor touched.
}

TEST_F(Cache, AnEntryOthersCouldWriteIsAMiss) {
  const SceneSource studio = SceneSource::file(example("studio"));
  const CompileResult expected = uncached(studio);
  const fs::path entry = entry_of("studio");
  plant(entry.stem().string(), uncached(SceneSource::file(example("textured"))));
  fs::permissions(entry, fs::perms::group_write, fs::perm_options::add);
  expect_same_outputs(Compiler(noted(dir_)).build(studio), expected);
  EXPECT_NE(take_notes(CacheNote::Kind::Miss).find("the entry is writable by others"), std::string::npos);
  // The build's own entry is never writable by others, whatever the umask.
  const mode_t mask = ::umask(0);
  fs::remove(entry);
  ASSERT_TRUE(Compiler(CacheSettings{dir_}).build(studio).ok());
  ::umask(mask);
  EXPECT_EQ(fs::status(entry).permissions() & (fs::perms::group_write | fs::perms::others_write), fs::perms::none);
}

// A directory the user does not alone control is never read nor written,
// and the note names it and the fix.
class UntrustedDirectory : public Cache {
 protected:
  // Plants another scene's outputs as studio's entry, lets `make_untrusted`
  // change the directory, and builds studio through it.
  void expect_not_used(const std::function<void(const fs::path&)>& make_untrusted, const std::string& why) {
    const SceneSource studio = SceneSource::file(example("studio"));
    plant(entry_of("studio").stem().string(), uncached(SceneSource::file(example("textured"))));
    const std::string planted = read(entry_of("studio"));
    make_untrusted(dir_);
    expect_same_outputs(Compiler(noted(dir_)).build(studio), uncached(studio));
    const std::string warning = take_notes(CacheNote::Kind::Untrusted);
    EXPECT_NE(warning.find("the cache directory " + dir_.string()), std::string::npos) << warning;
    EXPECT_NE(warning.find(why), std::string::npos) << warning;
    EXPECT_EQ(read(entry_of("studio")), planted);  // Not written either.
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 1);
  }
};

TEST_F(UntrustedDirectory, WritableByItsGroup) {
  expect_not_used([](const fs::path& d) { fs::permissions(d, static_cast<fs::perms>(0775)); },
                  "is writable by others (mode 0775), so it is not used");
}

TEST_F(UntrustedDirectory, WritableByOthers) {
  expect_not_used([](const fs::path& d) { fs::permissions(d, fs::perms::all); },
                  "run `chmod go-w " + dir_.string() + "`");
}

TEST_F(UntrustedDirectory, OwnedByAnotherUser) {
  if (::geteuid() != 0) GTEST_SKIP() << "giving a directory to another user needs root";
  expect_not_used([](const fs::path& d) { ASSERT_EQ(::chown(d.c_str(), 65534, 65534), 0); },
                  "belongs to uid 65534, not to you (uid 0)");
}

TEST_F(UntrustedDirectory, ASymbolicLink) {
  const SceneSource studio = SceneSource::file(example("studio"));
  plant(entry_of("studio").stem().string(), uncached(SceneSource::file(example("textured"))));
  const fs::path link = dir_.string() + "_link";
  fs::remove(link);
  fs::create_directory_symlink(dir_, link);
  for (const fs::path& through : {link, fs::path(link.string() + "/")}) {
    expect_same_outputs(Compiler(noted(through)).build(studio), uncached(studio));
    EXPECT_NE(take_notes(CacheNote::Kind::Untrusted).find("is a symbolic link, so it is not used"), std::string::npos)
        << through;
  }
  fs::remove(link);
}

TEST_F(Cache, StaleTemporariesAreRemovedAndCounted) {
  fs::create_directories(dir_);
  const std::string key = entry_of("studio").stem().string();
  const pid_t dead = [] {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0);
    return child;
  }();
  const std::string self = std::to_string(::getpid());
  const auto temporary = [this](const std::string& name, std::chrono::hours age) { return aged(name, age); };
  using std::chrono::hours;
  const fs::path stale[] = {
      temporary("." + key + ".tmp." + std::to_string(dead) + ".abcdef", hours(0)),  // Its writer has died.
      temporary("." + key + ".tmp." + self + ".abcdef", hours(2)),                  // Too old for any writer.
      temporary("." + key + ".tmp.Xy12Zq", hours(2)),  // phongc 1's name, which says no writer.
  };
  const fs::path kept[] = {
      temporary("." + key + ".tmp." + self + ".ghijkl", hours(0)),                       // A live writer's.
      temporary("." + key + ".tmp.Ab34Cd", hours(0)), temporary("notes.txt", hours(2)),  // Not the cache's.
  };
  phongc::api::ShaderCache cache(noted(dir_));
  cache.store(key, uncached(SceneSource::file(example("studio"))));
  for (const auto& p : stale) EXPECT_FALSE(fs::exists(p)) << p;
  for (const auto& p : kept) EXPECT_TRUE(fs::exists(p)) << p;
  EXPECT_EQ(cache.statistics().stale_temporaries_removed, std::size(stale));
  const std::string removed = take_notes(CacheNote::Kind::Removed);
  EXPECT_NE(removed.find("process " + std::to_string(dead) + ", is no longer running"), std::string::npos) << removed;
  EXPECT_NE(removed.find("more than an hour old"), std::string::npos) << removed;
}

TEST_F(Cache, OnlyPhongcsOwnTemporariesAreRemoved) {
  // The directory may be one other programs keep hidden files in too.
  fs::create_directories(dir_);
  const std::string key = entry_of("studio").stem().string();
  using std::chrono::hours;
  const fs::path foreign[] = {
      aged(".foo.tmp.123.abcdef", hours(2)),
      aged("." + key + ".tmp.123.abcdef.swp", hours(2)),
      aged("." + key + ".tmp.123.abcde", hours(2)),
      aged("." + key + ".tmp.12a.abcdef", hours(2)),
      aged("." + key.substr(1) + ".tmp.123.abcdef", hours(2)),
      aged(".x" + key + ".tmp.Xy12Zq", hours(2)),
  };
  const fs::path own = aged("." + key + ".tmp.123.abcdef", hours(2));
  phongc::api::ShaderCache cache(noted(dir_));
  cache.store(key, uncached(SceneSource::file(example("studio"))));
  for (const auto& p : foreign) EXPECT_TRUE(fs::exists(p)) << p;
  EXPECT_FALSE(fs::exists(own));
  EXPECT_EQ(cache.statistics().stale_temporaries_removed, 1u);
}

TEST_F(Cache, ARunOfHitsOnlyRemovesStaleTemporariesToo) {
  const SceneSource studio = SceneSource::file(example("studio"));
  ASSERT_TRUE(Compiler(CacheSettings{dir_}).build(studio).ok());
  const fs::path stale = aged("." + entry_of("studio").stem().string() + ".tmp.1.abcdef", std::chrono::hours(2));
  const Compiler compiler(noted(dir_));
  ASSERT_TRUE(compiler.build(studio).ok());
  EXPECT_NE(take_notes(CacheNote::Kind::Hit), "");
  EXPECT_FALSE(fs::exists(stale));
}

TEST_F(Cache, ALinkToAHugeFileEvictsNothing) {
  fs::create_directories(dir_);
  const fs::path huge = dir_.string() + "_huge";
  { std::ofstream(huge) << "x"; }
  fs::resize_file(huge, std::uintmax_t{1} << 40);  // Sparse: a terabyte that takes no room.
  fs::create_symlink(huge, dir_ / "0000.phongc");  // Named as an entry, and the oldest of all.
  fs::create_symlink(huge, dir_ / "huge");
  fs::create_hard_link(huge, dir_ / "foreign.bin");  // A file of its own that is no entry.
  fs::last_write_time(dir_ / "foreign.bin", fs::file_time_type::clock::now() - std::chrono::hours(24));
  const Compiler compiler(noted(dir_, std::uintmax_t{1} << 20));
  ASSERT_TRUE(compiler.build(SceneSource::file(example("studio"))).ok());
  ASSERT_TRUE(compiler.build(SceneSource::file(example("textured"))).ok());
  EXPECT_TRUE(fs::is_regular_file(entry_of("studio")));
  EXPECT_TRUE(fs::is_regular_file(entry_of("textured")));
  EXPECT_TRUE(fs::is_symlink(dir_ / "0000.phongc"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "huge"));
  EXPECT_EQ(fs::file_size(dir_ / "foreign.bin"), std::uintmax_t{1} << 40);
  EXPECT_EQ(fs::file_size(huge), std::uintmax_t{1} << 40);
  EXPECT_EQ(take_notes(CacheNote::Kind::Removed), "");
  fs::remove(huge);
}

}  // namespace
