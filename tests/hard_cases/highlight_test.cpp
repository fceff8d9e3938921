// Sharp highlights: the camera at ~1/sqrt(alpha) from the mirror direction,
// where x^alpha is about e^(-1/2) and a naive pow(R.V, alpha) loses accuracy
// in proportion to alpha (1 - R.V cancels). The stable form the analysis
// picks for large shininess holds; the naive one, kept as the baseline,
// demonstrably does not, so these cases catch the hazard.
#include <gtest/gtest.h>

#include <cmath>

#include "compare/spread.h"
#include "pipeline/pipeline.h"
#include "support/runner.h"

namespace phongc {
namespace {

// A directional light straight down onto the z = 0 plane: R = +z at the
// origin; the camera at angle 1/sqrt(alpha) from it.
Scene highlight(double alpha) {
  Scene s;
  s.name = "highlight";
  const double t = 1 / std::sqrt(alpha);
  s.camera = {5 * std::sin(t), 0, 5 * std::cos(t)};
  s.material.specular = {{1, 1, 1}, false, true};
  s.material.shininess = alpha;
  s.directional_lights.push_back({{0, 0, -1}, {0, 0, 0}, {0, 0, 0}, {1, 1, 1}});
  return s;
}

const std::vector<Sample> kOrigin{{{0, 0, 0}, {0, 0, 1}, {1, 1, 1}}};

double relative_error(const Scene& scene, AnalysisOptions options, std::size_t* outside_bound = nullptr) {
  auto plan = analyse(scene, options);
  EXPECT_TRUE(plan.ok()) << format(plan.errors());
  auto v = verify(scene, *plan, kOrigin, test::runner(), BuildOptions{});
  EXPECT_TRUE(v.ok()) << format(v.errors());
  if (outside_bound) *outside_bound = v->bound.outside_bound;
  EXPECT_NEAR(v->reference[0][0], std::exp(-0.5), 0.01);  // The case is what it claims to be.
  return std::abs(v->colors[0][0] - v->reference[0][0]) / v->reference[0][0];
}

// Measured stable-form errors were 1.7e-8 to 4.2e-8 in fp32 and below 2e-16
// in fp64; the limits leave 10x (fp32) and 100x (fp64) of room.
TEST(Highlight, StableFormHoldsAtEveryShininess) {
  for (double alpha : {128.0, 2048.0, 1e4, 1e6}) {
    for (auto [tier, limit] : {std::pair{Precision::Fp32, 5e-7}, std::pair{Precision::Fp64, 2e-14}}) {
      std::size_t outside = 0;
      const double error =
          relative_error(highlight(alpha), {.precision = tier, .power = AnalysisOptions::PowerForm::Stable}, &outside);
      EXPECT_LT(error, limit) << "alpha " << alpha << " " << name(tier);
      EXPECT_EQ(outside, 0u) << "alpha " << alpha << " " << name(tier);
    }
  }
}

TEST(Highlight, TheAutomaticChoiceIsAccurateInFp32) {
  for (double alpha : {128.0, 2048.0, 1e4, 1e6}) EXPECT_LT(relative_error(highlight(alpha), {}), 5e-7) << alpha;
}

// fp64 too. Measured on lavapipe, relative error at the highlight: the chain
// 2.9e-15 at 128 and 8.6e-14 at 1e4, pow (past the chain's limit) 1.2e-10 at
// 1e6; the stable form the analysis now picks 1.8e-16, 0 and 1.8e-16.
TEST(Highlight, TheAutomaticChoiceIsAccurateInFp64) {
  for (double alpha : {1e4, 1e6}) {
    auto plan = analyse(highlight(alpha), {.precision = Precision::Fp64});
    ASSERT_TRUE(plan.ok());
    EXPECT_EQ(plan->specular_power, SpecularPower::Stable) << alpha;
    EXPECT_LT(relative_error(highlight(alpha), {.precision = Precision::Fp64}), 2e-14) << alpha;
  }
  using Power = AnalysisOptions::PowerForm;
  EXPECT_GT(relative_error(highlight(1e6), {.precision = Precision::Fp64, .power = Power::Chain}), 1e-12);
}

TEST(Highlight, TheAnalysisPicksTheStableFormOnlyWhereTheHazardIsReached) {
  auto small = analyse(highlight(32.5));
  auto large = analyse(highlight(2048));
  ASSERT_TRUE(small.ok() && large.ok());
  EXPECT_EQ(small->specular_power, SpecularPower::Pow);
  EXPECT_EQ(large->specular_power, SpecularPower::Stable);
}

// Mixed fp16 (the specular factor in fp32 from the half vectors) on lavapipe,
// at the highlight and over the spread: every sample inside its bound, and
// the bound tighter than fp16 throughout. Measured at the highlight: 1.9e-4
// (alpha 128), 8.0e-4 (1e3), 2.2e-4 (1e4) relative; the bound 0.060, 0.30, 0.97.
TEST(Highlight, MixedFp16StaysInsideItsBound) {
  for (double alpha : {128.0, 1e3, 1e4}) {
    const Scene scene = highlight(alpha);
    std::vector<Sample> samples = kOrigin;
    for (const auto& s : sample_spread(scene)) samples.push_back(s);
    auto at_highlight = [&](AnalysisOptions::Mixed mixed, bool* passed) {
      auto plan = analyse(scene, {.precision = Precision::Fp16, .mixed = mixed});
      EXPECT_TRUE(plan.ok());
      auto v = verify(scene, *plan, samples, test::runner(), BuildOptions{});
      EXPECT_TRUE(v.ok()) << format(v.errors());
      if (passed) *passed = v->passed();
      EXPECT_EQ(v->bound.outside_bound, 0u) << alpha;
      return v->bounds[0][0];
    };
    bool passed = false;
    const double mixed = at_highlight(AnalysisOptions::Mixed::Automatic, &passed);
    EXPECT_TRUE(passed) << alpha;
    EXPECT_LT(mixed, at_highlight(AnalysisOptions::Mixed::None, nullptr)) << alpha;
  }
}

TEST(Highlight, TheNaiveBaselineFailsWhereTheStableFormHolds) {
  // fp32, builtin pow: measured 2e-4 at 2048, 5e-4 at 1e4, 3% at 1e6.
  using Power = AnalysisOptions::PowerForm;
  EXPECT_GT(relative_error(highlight(1e4), {.power = Power::Builtin}), 1e-4);
  EXPECT_GT(relative_error(highlight(1e6), {.power = Power::Builtin}), 1e-2);
}

}  // namespace
}  // namespace phongc
