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

// Every tier on every example, each within its own tolerance (tolerance_for).
TEST_P(Example, EveryPrecisionTierMatchesTheOracle) {
  auto scene = load_scene_file(fs::path(PHONGC_SOURCE_DIR) / "examples" / (GetParam() + ".json"));
  ASSERT_TRUE(scene.ok());
  const auto samples = sample_spread(*scene);
  for (auto precision : {Precision::Fp16, Precision::Fp32, Precision::Fp64}) {
    AnalysisOptions options;
    options.precision = precision;
    auto plan = analyse(*scene, options);
    ASSERT_TRUE(plan.ok()) << format(plan.errors());
    auto result = verify(*scene, *plan, samples, runner(), BuildOptions{});
    ASSERT_TRUE(result.ok()) << format(result.errors());
    const Comparison& c = result->comparison;
    EXPECT_TRUE(c.passed()) << name(precision) << ": " << c.failures << " failures, worst " << c.worst_ratio;
    EXPECT_EQ(c.non_finite, 0u) << name(precision);
    EXPECT_EQ(result->outside_bound, 0u) << name(precision) << ": worst " << result->worst_bound_ratio << " of bound";
    if (precision == Precision::Fp64) {
      // An ordinary scene in double agrees with the 113-bit oracle to 1e-9
      // relative wherever the value is not tiny (1e-6 of the largest).
      double largest = 0;
      for (const auto& r : result->reference) largest = std::max({largest, r[0], r[1], r[2]});
      for (std::size_t i = 0; i < samples.size(); ++i)
        for (int k = 0; k < 3; ++k) {
          const double ref = result->reference[i][k];
          if (ref > 1e-6 * largest) {
            EXPECT_LE(std::abs(result->colors[i][k] - ref), 1e-9 * ref) << i;
          }
        }
    }
  }
}

// Every algorithm variant in every tier stays within the tier's tolerance.
TEST_P(Example, EveryVariantInEveryTierMatchesTheOracle) {
  auto scene = load_scene_file(fs::path(PHONGC_SOURCE_DIR) / "examples" / (GetParam() + ".json"));
  ASSERT_TRUE(scene.ok());
  const auto samples = sample_spread(*scene);
  using Power = AnalysisOptions::PowerForm;
  for (auto precision : {Precision::Fp16, Precision::Fp32, Precision::Fp64}) {
    for (AnalysisOptions options : {AnalysisOptions{.power = Power::Builtin}, AnalysisOptions{.power = Power::Stable},
                                    AnalysisOptions{.normalize = NormalizeForm::Plain},
                                    AnalysisOptions{.sum = SumForm::Compensated}}) {
      options.precision = precision;
      auto plan = analyse(*scene, options);
      ASSERT_TRUE(plan.ok()) << format(plan.errors());
      auto result = verify(*scene, *plan, samples, runner(), BuildOptions{});
      ASSERT_TRUE(result.ok()) << format(result.errors());
      EXPECT_TRUE(result->comparison.passed())
          << name(precision) << " variant " << static_cast<int>(options.power) << static_cast<int>(options.normalize)
          << static_cast<int>(options.sum) << ": worst " << result->comparison.worst_ratio;
      EXPECT_EQ(result->outside_bound, 0u) << name(precision) << ": worst " << result->worst_bound_ratio;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Example, ::testing::ValuesIn(example_scenes()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace phongc
