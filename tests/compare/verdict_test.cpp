// compare/verdict: the one rule a sample or a pixel is judged by against its
// propagated bound, and the summary both verifications carry.
#include "compare/verdict.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace phongc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(BoundVerdict, WithinItsBoundASamplePassesAndSaysHowClose) {
  BoundVerdict v;
  EXPECT_DOUBLE_EQ(judge({0.5, 0.25, 0}, {0.5, 0.2, 0}, {0.1, 0.1, 0}, v), 0.5);
  EXPECT_TRUE(v.passed());
  EXPECT_EQ(v.checked, 1u);
  EXPECT_DOUBLE_EQ(v.worst_bound_ratio, 0.5);
  EXPECT_DOUBLE_EQ(v.max_abs_error, 0.05);
  EXPECT_DOUBLE_EQ(v.max_rel_error, 0.25);  // Relative to 0.2; the channel whose reference is 0 is not counted.
  EXPECT_EQ(v.largest_bound, 0.1);
}

TEST(BoundVerdict, OneChannelOutsideFailsTheSample) {
  BoundVerdict v;
  (void)judge({0, 0, 0}, {0, 0, 0}, {0, 0, 0}, v);  // Exact where nothing is allowed: inside.
  EXPECT_EQ(judge({1, 2, 3.5}, {1, 2, 3}, {0.1, 0.1, 0.25}, v), 2);
  EXPECT_EQ(v.checked, 2u);
  EXPECT_EQ(v.outside_bound, 1u);
  EXPECT_FALSE(v.passed());
  EXPECT_EQ(v.worst_bound_ratio, 2);
}

// An error where the bound is 0 is outside, with a ratio of +inf, but does
// not make the worst ratio +inf: that would say nothing of the others.
TEST(BoundVerdict, AnErrorWhereNoneIsAllowedIsOutsideWithoutHidingTheRest) {
  BoundVerdict v;
  EXPECT_EQ(judge({1e-9, 0.5, 0.5}, {0, 0.5, 0.4}, {0, 0.2, 0.2}, v), kInf);
  EXPECT_EQ(v.outside_bound, 1u);
  EXPECT_DOUBLE_EQ(v.worst_bound_ratio, 0.5);
}

TEST(BoundVerdict, NotANumberIsOutside) {
  BoundVerdict v;
  EXPECT_EQ(judge({kNaN, 0, 0}, {0.5, 0, 0}, {1, 1, 1}, v), kInf);
  EXPECT_EQ(v.outside_bound, 1u);
  BoundVerdict w;
  EXPECT_EQ(judge({0.5, 0, 0}, {0.5, 0, 0}, {kNaN, 1, 1}, w), kInf);
  EXPECT_EQ(w.outside_bound, 1u);
}

TEST(BoundRatio, ZeroInfinityAndTheQuotient) {
  EXPECT_EQ(bound_ratio(0, 0), 0);
  EXPECT_EQ(bound_ratio(1, 0), kInf);
  EXPECT_EQ(bound_ratio(kNaN, 1), kInf);
  EXPECT_EQ(bound_ratio(1, 4), 0.25);
}

}  // namespace
}  // namespace phongc
