#include "compare/compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "compare/spread.h"
#include "compare/tolerance.h"
#include "reference/reference.h"
#include "support/scenes.h"
#include "values/held.h"

namespace phongc {
namespace {

TEST(Compare, MixedTolerancePassesAndFails) {
  Tolerance t;
  t.relative = 0.01;
  t.absolute = {0.001, 0.001, 0.001};
  // 1.0 vs 1.02: error 0.02 > 0.001 + 0.01 * 1.02 -> fails, in red only.
  auto c = compare({{1.0f, 0.0f, 0.5f}}, {{1.02, 0.0005, 0.5}}, t);
  EXPECT_EQ(c.failures, 1u);
  EXPECT_GT(c.worst_ratio, 1.0);
  c = compare({{1.0f, 0.0f, 0.5f}}, {{1.0099, 0.0005, 0.5}}, t);
  EXPECT_TRUE(c.passed());
  EXPECT_NEAR(c.max_abs_error, 0.0099, 1e-7);
}

TEST(Compare, ZeroReferenceIsJudgedByAbsoluteErrorAlone) {
  Tolerance t;
  t.relative = 0.5;
  auto c = compare({{1e-30f, 0, 0}}, {{0, 0, 0}}, t);
  EXPECT_FALSE(c.passed());
  EXPECT_EQ(c.max_rel_error, 0);
}

TEST(Compare, NonFiniteOutputAlwaysFails) {
  Tolerance t;
  t.relative = 1e30;
  t.absolute = {1e30, 1e30, 1e30};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto c = compare({{nan, 0, 0}, {0, std::numeric_limits<float>::infinity(), 0}}, {{0, 0, 0}, {0, 0, 0}}, t);
  EXPECT_EQ(c.failures, 2u);
  EXPECT_EQ(c.non_finite, 2u);
}

TEST(Compare, DoubleOutputIsJudgedAtDoublePrecision) {
  // fp64 probes' colours come back as doubles: errors far below fp32's
  // resolution still count.
  Tolerance t;
  t.absolute = {1e-13, 1e-13, 1e-13};
  auto c = compare({{1.0 + 1e-12, 0.5, 0.25}}, {{1.0, 0.5, 0.25}}, t);
  EXPECT_FALSE(c.passed());
  EXPECT_NEAR(c.max_abs_error, 1e-12, 1e-15);
  t.absolute = {1e-11, 1e-11, 1e-11};
  EXPECT_TRUE(compare({{1.0 + 1e-12, 0.5, 0.25}}, {{1.0, 0.5, 0.25}}, t).passed());
}

TEST(Compare, LengthMismatchFails) { EXPECT_EQ(compare({}, {{0, 0, 0}}, Tolerance{}).failures, 1u); }

TEST(Spread, CoversSurfacesAndEveryDegeneratePoint) {
  Scene s = test::one_directional_light();
  s.point_lights.push_back({{0.1, 0.2, 0.3}, {}, {1, 1, 1}, {}});
  const auto samples = sample_spread(s);
  EXPECT_EQ(samples.size(), 2048u + 32 * 32 + 1 + 2);
  auto has = [&](std::array<float, 3> position, std::array<float, 3> normal) {
    for (const auto& x : samples)
      if (x.position == position && x.normal == normal) return true;
    return false;
  };
  EXPECT_TRUE(has({0.1f, 0.2f, 0.3f}, {0, 1, 0}));    // On the point light.
  EXPECT_TRUE(has({0, 0, 5}, {0, 0, 1}));             // On the camera.
  EXPECT_TRUE(has({0.25f, 0.5f, 0.75f}, {0, 0, 0}));  // Zero normal.
  EXPECT_EQ(samples, sample_spread(s));               // Deterministic.
}

TEST(Spread, ReferenceIsFiniteEverywhere) {
  Scene s = test::one_directional_light();
  s.point_lights.push_back({{0, 1, 0}, {}, {1, 1, 1}, {1, 1, 1}});
  for (const auto& c : reference::shade_all<double>(rounded_into(s, kBinary32), sample_spread(s)))
    for (double v : c) EXPECT_TRUE(std::isfinite(v));
}

TEST(Tolerance, GrowsWithShininessAndScene) {
  Scene s = test::one_directional_light();
  const Tolerance low = fp32_tolerance(s);
  s.material.shininess = 200;
  EXPECT_GT(fp32_tolerance(s).absolute[0], low.absolute[0]);
  // B = 0.2*0.1 + 0.5*1 + 0.25*2 = 1.02; alpha = 2: (8 + 8) * 2^-20 * 1.02.
  EXPECT_DOUBLE_EQ(low.absolute[0], 16 * 0x1p-20 * 1.02);
}

}  // namespace
}  // namespace phongc
