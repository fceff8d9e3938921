// Every example scene, on the Vulkan device, against the reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "compare/spread.h"
#include "load/load.h"
#include "pipeline/pipeline.h"
#include "support/runner.h"

namespace phongc {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> example_scenes() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(fs::path(PHONGC_SOURCE_DIR) / "examples"))
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

using test::runner;

class Example : public ::testing::TestWithParam<std::string> {};

// The tolerance is fp32_tolerance (compare/tolerance.cpp, README
// "Tolerances"): derived from the fp32 operation errors, not fitted to the data.
TEST_P(Example, ProbeMatchesReferenceOnTheSpread) {
  auto scene = load_scene_file(fs::path(PHONGC_SOURCE_DIR) / "examples" / (GetParam() + ".json"));
  ASSERT_TRUE(scene.ok()) << format(scene.errors());
  auto plan = analyse(*scene);
  ASSERT_TRUE(plan.ok()) << format(plan.errors());
  auto result = verify(*scene, *plan, sample_spread(*scene), runner(), BuildOptions{});
  ASSERT_TRUE(result.ok()) << format(result.errors());
  const Comparison& c = result->comparison;
  EXPECT_EQ(c.non_finite, 0u);
  EXPECT_TRUE(c.passed()) << c.failures << " samples out of tolerance; worst sample " << c.worst_sample << " at "
                          << c.worst_ratio << " of its tolerance";
  RecordProperty("max_abs_error", std::to_string(c.max_abs_error));
  RecordProperty("worst_ratio", std::to_string(c.worst_ratio));
}

TEST_P(Example, EveryOptimisationLevelAndTargetAgrees) {
  auto scene = load_scene_file(fs::path(PHONGC_SOURCE_DIR) / "examples" / (GetParam() + ".json"));
  ASSERT_TRUE(scene.ok());
  auto plan = analyse(*scene);
  ASSERT_TRUE(plan.ok());
  const auto samples = sample_spread(*scene);
  for (auto level : {OptimisationLevel::None, OptimisationLevel::Size}) {
    for (auto env : {TargetEnv::Vulkan1_0, TargetEnv::Vulkan1_3}) {
      auto result = verify(*scene, *plan, samples, runner(), BuildOptions{env, level});
      ASSERT_TRUE(result.ok()) << format(result.errors());
      EXPECT_TRUE(result->comparison.passed());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Example, ::testing::ValuesIn(example_scenes()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace phongc
