#include "bound/bound.h"

#include <gtest/gtest.h>

#include <cmath>

#include "compare/spread.h"
#include "compare/tolerance.h"
#include "support/scenes.h"

namespace phongc {
namespace {

Scene lit_scene() {
  Scene s = test::one_directional_light();
  s.material.shininess = 12.5;
  s.point_lights.push_back({{1, 2, 3}, {0.01, 0.02, 0.03}, {1, 0.5, 0.25}, {1, 1, 1}});
  return s;
}

double largest_bound(const Scene& scene, AnalysisOptions options, const std::vector<Sample>& samples) {
  auto plan = analyse(scene, options);
  EXPECT_TRUE(plan.ok());
  double largest = 0;
  for (const auto& b : error_bounds(*plan, as_held_by(scene, options.precision), samples))
    for (double x : b) largest = std::max(largest, x);
  return largest;
}

TEST(Bound, FiniteAndNonNegativeOverTheSpread) {
  const Scene s = lit_scene();
  auto plan = analyse(s);
  ASSERT_TRUE(plan.ok());
  for (const auto& b : error_bounds(*plan, as_held_by(s, Precision::Fp32), sample_spread(s)))
    for (double x : b) {
      EXPECT_TRUE(std::isfinite(x));
      EXPECT_GE(x, 0);
    }
}

TEST(Bound, OrderedByPrecision) {
  const Scene s = lit_scene();
  const auto samples = sample_spread(s);
  const double half = largest_bound(s, {.precision = Precision::Fp16}, samples);
  const double single = largest_bound(s, {.precision = Precision::Fp32}, samples);
  const double twice = largest_bound(s, {.precision = Precision::Fp64}, samples);
  EXPECT_GT(half, 100 * single);
  EXPECT_GT(single, 1e6 * twice);
}

// In one form: pow's loss near the highlight grows with alpha. (The
// automatic choice turns stable at 128, whose bound scales the vectors'
// errors by |R - V| and is the smaller at 1000.5.)
TEST(Bound, GrowsWithShininess) {
  Scene s = lit_scene();
  const auto samples = sample_spread(s);
  const AnalysisOptions pow{.power = AnalysisOptions::PowerForm::Builtin};
  const double low = largest_bound(s, pow, samples);
  s.material.shininess = 1000.5;
  EXPECT_GT(largest_bound(s, pow, samples), low);
}

TEST(Bound, PlainNormalisationPromisesNothingWhereDotOverflows) {
  const Scene s = lit_scene();
  const std::vector<Sample> huge_normal{{{0, 0, 0}, {0, 0, 1e22f}, {1, 1, 1}}};
  EXPECT_TRUE(std::isinf(largest_bound(s, {.normalize = NormalizeForm::Plain}, huge_normal)));
  EXPECT_TRUE(std::isfinite(largest_bound(s, {.normalize = NormalizeForm::Scaled}, huge_normal)));
}

TEST(Bound, ZeroNormalIsAmbientOnlyAndNearlyExact) {
  const Scene s = lit_scene();
  const std::vector<Sample> zero{{{0.5f, 0, 0}, {0, 0, 0}, {1, 1, 1}}};
  // Only the folded ambient constant's rounding: 4 u of 0.2 * 0.11.
  EXPECT_LE(largest_bound(s, {}, zero), 4 * 0x1p-24 * 0.2 * 0.14);
}

}  // namespace
}  // namespace phongc
