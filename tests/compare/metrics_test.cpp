// Error metrics against an oracle, on lists whose answers are known exactly.
#include "compare/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "compare/spread.h"
#include "reference/oracle.h"
#include "reference/reference.h"
#include "support/scenes.h"
#include "values/held.h"

namespace phongc {
namespace {

using Colors = std::vector<std::array<double, 3>>;

double two_to(int e) { return std::ldexp(1.0, e); }

std::string describe(const ErrorMetrics& m) {
  char text[200];
  std::snprintf(text, sizeof text, "max_ulp %.4g max_rel %.3g p999_rel %.3g median_rel %.3g max_lsb8 %.3g codes %zu",
                m.max_ulp, m.max_rel, m.p999_rel, m.median_rel, m.max_lsb8, m.off_by_one_code);
  return text;
}

TEST(UlpOf, OneIsTheSpacingAboveIt) {
  EXPECT_EQ(ulp_of(1.0, kBinary16), two_to(-10));
  EXPECT_EQ(ulp_of(1.0, kBinary32), two_to(-23));
  EXPECT_EQ(ulp_of(1.0, kBinary64), two_to(-52));
  EXPECT_EQ(ulp_of(-1.0, kBinary32), two_to(-23));
  EXPECT_EQ(ulp_of(1.99, kBinary32), two_to(-23));
  // Just below a power of two the spacing is half.
  EXPECT_EQ(ulp_of(0.75, kBinary16), two_to(-11));
  EXPECT_EQ(ulp_of(std::nextafter(1.0, 0.0), kBinary32), two_to(-24));
  EXPECT_EQ(ulp_of(std::nextafter(1.0, 0.0), kBinary64), two_to(-53));
  EXPECT_EQ(ulp_of(1024.0, kBinary16), 1.0);
  EXPECT_EQ(ulp_of(65504.0, kBinary16), 32.0);
}

TEST(UlpOf, ZeroAndSubnormalsUseTheSmallestSubnormal) {
  EXPECT_EQ(ulp_of(0.0, kBinary16), two_to(-24));
  EXPECT_EQ(ulp_of(0.0, kBinary32), two_to(-149));
  EXPECT_EQ(ulp_of(0.0, kBinary64), two_to(-1074));
  EXPECT_EQ(ulp_of(-0.0, kBinary64), two_to(-1074));
  EXPECT_EQ(ulp_of(1e-6, kBinary16), two_to(-24));
  EXPECT_EQ(ulp_of(two_to(-14), kBinary16), two_to(-24));  // The smallest normal: same spacing.
  EXPECT_EQ(ulp_of(two_to(-13), kBinary16), two_to(-23));
  EXPECT_EQ(ulp_of(1e-40, kBinary32), two_to(-149));
  EXPECT_EQ(ulp_of(std::numeric_limits<double>::denorm_min(), kBinary64), two_to(-1074));
}

TEST(UlpOf, BeyondTheRangeKeepsTheTopBinade) {
  EXPECT_EQ(ulp_of(1e6, kBinary16), 32.0);
  EXPECT_EQ(ulp_of(1e300, kBinary32), two_to(104));
  EXPECT_EQ(ulp_of(std::numeric_limits<double>::max(), kBinary64), two_to(971));
  EXPECT_TRUE(std::isnan(ulp_of(std::numeric_limits<double>::infinity(), kBinary32)));
  EXPECT_TRUE(std::isnan(ulp_of(std::numeric_limits<double>::quiet_NaN(), kBinary32)));
}

TEST(MeasureErrors, PercentilesAreNearestRank) {
  // 1000 samples, 3000 channels, oracle 1: relative errors j 2^-30, j = 0..2999, in a scrambled order.
  Colors actual, oracle;
  for (int i = 0; i < 1000; ++i) {
    std::array<double, 3> a{};
    for (int c = 0; c < 3; ++c) a[c] = 1 + ((3 * i + c) * 7 % 3000) * two_to(-30);
    actual.push_back(a);
    oracle.push_back({1, 1, 1});
  }
  const ErrorMetrics m = measure_errors(actual, oracle, kBinary64);
  EXPECT_EQ(m.samples, 1000u);
  EXPECT_EQ(m.max_rel, 2999 * two_to(-30));
  EXPECT_EQ(m.p999_rel, 2996 * two_to(-30));    // Rank ceil(0.999 * 3000) = 2997.
  EXPECT_EQ(m.median_rel, 1499 * two_to(-30));  // Rank ceil(0.5 * 3000) = 1500.
  EXPECT_EQ(m.max_ulp, 2999 * two_to(22));      // 2999 2^-30 / 2^-52.
  EXPECT_EQ(m.non_finite, 0u);
}

TEST(MeasureErrors, PercentilesOfShortLists) {
  // One sample with an exact oracle 4 and relative errors 1/8, 1/4, 1/2. With n <= 1000 errors
  // p999 is the largest (rank ceil(0.999 n) = n).
  Colors actual{{4.5, 5, 6}}, oracle{{4, 4, 4}};
  ErrorMetrics m = measure_errors(actual, oracle, kBinary32);
  EXPECT_EQ(m.max_rel, 0.5);
  EXPECT_EQ(m.p999_rel, 0.5);     // Rank ceil(2.997) = 3.
  EXPECT_EQ(m.median_rel, 0.25);  // Rank ceil(1.5) = 2.
  // Two channels: the median is the lower one.
  m = measure_errors({{4.5, 0, 6}}, {{4, 0, 4}}, kBinary32);
  EXPECT_EQ(m.median_rel, 0.125);
  EXPECT_EQ(m.p999_rel, 0.5);
  // No channel with a non-zero oracle: every relative metric is 0; the ulp one still counts.
  m = measure_errors({{two_to(-149), 0, 0}}, {{0, 0, 0}}, kBinary32);
  EXPECT_EQ(m.max_rel, 0);
  EXPECT_EQ(m.median_rel, 0);
  EXPECT_EQ(m.p999_rel, 0);
  EXPECT_EQ(m.max_ulp, 1);
  m = measure_errors({}, {}, kBinary16);
  EXPECT_EQ(m.samples, 0u);
  EXPECT_EQ(m.max_ulp, 0);
}

TEST(MeasureErrors, UlpsAreOfTheFormatAtTheOraclesValue) {
  const Colors actual{{1 + 3 * two_to(-23), 0.5, 0}}, oracle{{1, 0.5 + two_to(-24), 0}};
  EXPECT_EQ(measure_errors(actual, oracle, kBinary32).max_ulp, 3);
  EXPECT_EQ(measure_errors(actual, oracle, kBinary16).max_ulp, 3 * two_to(-13));
  EXPECT_EQ(measure_errors(actual, oracle, kBinary64).max_ulp, 3 * two_to(29));
  // At the oracle's value, not the actual one: 1 - 2^-24 against 1 is one float ulp below 1, half a ulp of 1.
  EXPECT_EQ(measure_errors({{1 - two_to(-24), 0, 0}}, {{1, 0, 0}}, kBinary32).max_ulp, 0.5);
}

TEST(MeasureErrors, EightBitErrorsAreOnTheClampedValues) {
  // Channel 0: 0.5 vs 0.5 + 1/255: one lsb, codes 128 vs 129. Channel 1: both above 1. Channel 2: both below 0.
  ErrorMetrics m = measure_errors({{0.5 + 1.0 / 255, 3, -1}}, {{0.5, 1.5, -0.25}}, kBinary32);
  EXPECT_NEAR(m.max_lsb8, 1, 1e-12);
  EXPECT_EQ(m.off_by_one_code, 1u);
  // 0.2 * 255 = 51, 0.2001 * 255 = 51.03: the same code, a fraction of an lsb apart.
  m = measure_errors({{0.2001, 1, 0}}, {{0.2, 1.25, 0}}, kBinary32);
  EXPECT_NEAR(m.max_lsb8, 0.0255, 1e-12);
  EXPECT_EQ(m.off_by_one_code, 0u);
  // round(127.5) = 128 (halves away from zero) but 0.4999 * 255 = 127.47 -> 127.
  m = measure_errors({{0.4999, 0, 0}}, {{0.5, 0, 0}}, kBinary32);
  EXPECT_EQ(m.off_by_one_code, 1u);
  // A sample counts once however many of its channels differ; codes apart by more than one count too.
  m = measure_errors({{0.5 + 1.0 / 255, 0, 1}, {0.1, 0.1, 0.1}, {0, 0.9, 0}},
                     {{0.5, 1.0 / 255, 0}, {0.1, 0.1, 0.1}, {0, 0.5, 0}}, kBinary32);
  EXPECT_EQ(m.off_by_one_code, 2u);
  EXPECT_NEAR(m.max_lsb8, 255, 1e-9);
}

TEST(MeasureErrors, NonFiniteSamplesAreCountedAndLeftOut) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const Colors actual{{nan, 1, 1}, {1, -inf, 1}, {1, 1, 1}, {1, 1, 1.5}, {1, 1, 1}};
  const Colors oracle{{1, 1, 1}, {1, 1, 1}, {1, inf, 0.25}, {1, 1, 1}, {1, 1, 1}};
  const ErrorMetrics m = measure_errors(actual, oracle, kBinary32);
  EXPECT_EQ(m.samples, 5u);
  EXPECT_EQ(m.non_finite, 3u);
  EXPECT_EQ(m.max_rel, 0.5);  // Sample 3 only; sample 2's 1 vs 0.25 is left out with its infinite channel.
  EXPECT_EQ(m.max_ulp, 0.5 * two_to(23));
  EXPECT_EQ(m.off_by_one_code, 0u);  // Both 1.5 and 1 clamp to 1.
}

TEST(MeasureErrors, MismatchedLengthsAreRefused) {
  EXPECT_THROW(measure_errors({{1, 1, 1}}, {}, kBinary32), std::invalid_argument);
}

// The double and float references against the oracle on the built-in spread of
// an ordinary scene, rounded as an fp32 shader holds it. pow(R.V, 32)
// multiplies R.V's relative error by 32, so each is up to some hundred and
// fifty ulps of its own format away (162 for double, 125 for float, measured),
// and nothing is non-finite.
TEST(MeasureErrors, ReferencesAgainstTheOracleOnTheSpread) {
  Scene s = test::one_directional_light();
  s.directional_lights[0].direction = {-0.3, 0.2, -1};
  s.point_lights.push_back({{1, 2, 3}, {0.01, 0.01, 0.01}, {3, 3, 3}, {1, 1, 1}});
  s.material.shininess = 32;
  const Scene rounded = rounded_into(s, kBinary32);
  const auto samples = sample_spread(s);
  const auto oracle = reference::oracle_colors(rounded, samples);
  const ErrorMetrics d = measure_errors(reference::shade_all<double>(rounded, samples), oracle, kBinary64);
  EXPECT_EQ(d.samples, samples.size());
  EXPECT_EQ(d.non_finite, 0u);
  EXPECT_LE(d.max_ulp, 512);
  EXPECT_LE(d.max_rel, 1e-13);
  EXPECT_EQ(d.off_by_one_code, 0u);
  Colors f;
  for (const auto& c : reference::shade_all<float>(rounded, samples)) f.push_back({c[0], c[1], c[2]});
  const ErrorMetrics m = measure_errors(f, oracle, kBinary32);
  EXPECT_EQ(m.non_finite, 0u);
  EXPECT_GE(m.max_ulp, 1);
  EXPECT_LE(m.max_ulp, 1024);
  EXPECT_LE(m.median_rel, m.p999_rel);
  EXPECT_LE(m.p999_rel, m.max_rel);
  RecordProperty("double", describe(d));
  RecordProperty("float", describe(m));
}

}  // namespace
}  // namespace phongc
