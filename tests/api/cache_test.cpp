// The content-addressed cache: a hit gives the stored bytes without
// building, any change of value or option misses, and entries survive
// concurrent writers, corruption and eviction.
#include <gtest/gtest.h>
#include <phongc/phongc.hpp>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <thread>

#include "api/cache.h"
#include "example.h"
#include "load/load.h"
#include "load/read_file.h"

namespace {

namespace fs = std::filesystem;
using phongc::api_test::example;
using phongc::CacheSettings;
using phongc::CompileOptions;
using phongc::CompileResult;
using phongc::Compiler;
using phongc::SceneSource;

class Cache : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("phongc_cache_" + std::to_string(::getpid()) + "_" +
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
  fs::path dir_;
};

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
  // An entry phongc could not have built comes back as stored: the hit did not build.
  CompileResult planted;
  planted.spirv = {0x07230203, 1, 2, 3};
  planted.glsl = "planted";
  phongc::api::ShaderCache(CacheSettings{dir_}).store(key(phongc::load::read_file(example("studio"), 1 << 20).value()),
                                                      planted);
  const CompileResult from_cache = Compiler(CacheSettings{dir_}).build(studio);
  EXPECT_EQ(from_cache.spirv, planted.spirv);
  EXPECT_EQ(from_cache.glsl, "planted");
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
  for (const auto& changed : {replaced("0.7", "0.7000000000000001"), replaced("\"k\"", "\"l\""),
                              replaced("32}", "33}"), replaced("[2, 2, 2], \"diffuse\"", "[2, 2, -2], \"diffuse\""),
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
  const CompileResult r = Compiler(CacheSettings{dir_}).build(SceneSource::file(example("studio")));
  EXPECT_TRUE(r.ok()) << r.diagnostics_text();
  EXPECT_TRUE(fs::is_regular_file(dir_));
  fs::remove(dir_);
}

}  // namespace
