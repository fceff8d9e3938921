// The files under data/ are shared with tests/schema/check_schema.py, so the
// loader and the published schema are held to the same verdicts.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "load/load.h"

namespace phongc {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> files(const std::string& kind, const std::string& verdict) {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(fs::path(PHONGC_SOURCE_DIR) / "tests/load/data" / kind / verdict))
    if (entry.path().extension() == ".json") out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(DataFiles, ValidScenesLoad) {
  auto paths = files("scene", "valid");
  EXPECT_FALSE(paths.empty());
  for (const auto& path : paths) {
    Result<Scene> scene = load_scene_file(path);
    EXPECT_TRUE(scene.ok()) << path << "\n" << (scene.ok() ? "" : format(scene.errors()));
  }
}

TEST(DataFiles, InvalidScenesAreRejected) {
  auto paths = files("scene", "invalid");
  EXPECT_FALSE(paths.empty());
  for (const auto& path : paths) EXPECT_FALSE(load_scene_file(path).ok()) << path;
}

TEST(DataFiles, ValidSamplesLoad) {
  auto paths = files("samples", "valid");
  EXPECT_FALSE(paths.empty());
  for (const auto& path : paths) {
    Result<SampleSet> set = load_samples_file(path);
    EXPECT_TRUE(set.ok()) << path << "\n" << (set.ok() ? "" : format(set.errors()));
  }
}

TEST(DataFiles, InvalidSamplesAreRejected) {
  auto paths = files("samples", "invalid");
  EXPECT_FALSE(paths.empty());
  for (const auto& path : paths) EXPECT_FALSE(load_samples_file(path).ok()) << path;
}

}  // namespace
}  // namespace phongc
