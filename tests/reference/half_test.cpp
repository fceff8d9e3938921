// IEEE binary16 rounding (values/held.h rounds the scene with it: tests/values).
#include "reference/half.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "reference/reference.h"
#include "support/scenes.h"

namespace phongc {
namespace {

double two_to(int e) { return std::ldexp(1.0, e); }

TEST(RoundToHalf, RoundsToTheNearestBinary16Number) {
  EXPECT_EQ(round_to_half(1.0 / 3), 0.333251953125);  // 0x3555: 1365 * 2^-12.
  EXPECT_EQ(round_to_half(0.1), 0.0999755859375);     // 0x2E66.
  EXPECT_EQ(round_to_half(-2.0 / 3), -0.66650390625);
  EXPECT_EQ(round_to_half(1e-5), 168 * two_to(-24));  // Subnormal: 1e-5 * 2^24 = 167.77.
  EXPECT_EQ(round_to_half(1000.3), 1000.5);           // Spacing 0.5 in [512, 1024).
  for (double exact : {0.0, 1.0, -1.0, 0.5, 1024.0, 2048.0, 65504.0, -65504.0, two_to(-14), two_to(-24), 0.75})
    EXPECT_EQ(round_to_half(exact), exact) << exact;
}

TEST(RoundToHalf, TiesGoToEven) {
  // Spacing 2^-10 in [1, 2).
  EXPECT_EQ(round_to_half(1 + two_to(-11)), 1.0);                            // 1 is even.
  EXPECT_EQ(round_to_half(1 + 3 * two_to(-11)), 1 + two_to(-9));             // Between 1+2^-10 (odd) and 1+2^-9.
  EXPECT_EQ(round_to_half(1 + two_to(-11) + two_to(-40)), 1 + two_to(-10));  // Just above a tie.
  EXPECT_EQ(round_to_half(1 + two_to(-11) - two_to(-40)), 1.0);              // Just below.
  // Spacing 2 in [2048, 4096).
  EXPECT_EQ(round_to_half(2049.0), 2048.0);
  EXPECT_EQ(round_to_half(2051.0), 2052.0);
  EXPECT_EQ(round_to_half(-2051.0), -2052.0);
  // A tie that carries into the next binade.
  EXPECT_EQ(round_to_half(2047.5), 2048.0);
  // Subnormals: spacing 2^-24.
  EXPECT_EQ(round_to_half(3 * two_to(-25)), two_to(-23));  // Between 1 (odd) and 2 times 2^-24.
  EXPECT_EQ(round_to_half(5 * two_to(-25)), two_to(-23));  // Between 2 (even) and 3.
}

TEST(RoundToHalf, RoundsOnceStraightFromDouble) {
  // Through float this would round twice: float(x) = 1 + 2^-11, a tie, then to 1.
  EXPECT_EQ(round_to_half(1 + two_to(-11) + two_to(-30)), 1 + two_to(-10));
}

TEST(RoundToHalf, OverflowsToInfinity) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(round_to_half(65504.0), 65504.0);
  EXPECT_EQ(round_to_half(65519.99), 65504.0);
  EXPECT_EQ(round_to_half(65520.0), inf);  // The tie goes to the even 65536, which overflows.
  EXPECT_EQ(round_to_half(-65520.0), -inf);
  EXPECT_EQ(round_to_half(1e6), inf);
  EXPECT_EQ(round_to_half(std::numeric_limits<double>::max()), inf);
  EXPECT_EQ(round_to_half(-inf), -inf);
  EXPECT_TRUE(std::isnan(round_to_half(std::numeric_limits<double>::quiet_NaN())));
}

TEST(RoundToHalf, UnderflowsToAZeroOfTheSameSign) {
  EXPECT_EQ(round_to_half(1e-8), 0.0);         // The smallest subnormal is 2^-24 ~ 5.96e-8.
  EXPECT_EQ(round_to_half(two_to(-25)), 0.0);  // Half of it: a tie, to the even 0.
  EXPECT_EQ(round_to_half(two_to(-25) * (1 + two_to(-30))), two_to(-24));
  EXPECT_EQ(round_to_half(std::numeric_limits<double>::denorm_min()), 0.0);
  EXPECT_TRUE(std::signbit(round_to_half(-1e-8)));
  EXPECT_TRUE(std::signbit(round_to_half(-0.0)));
  EXPECT_FALSE(std::signbit(round_to_half(1e-8)));
}

#ifdef __FLT16_MANT_DIG__
// GCC 12 on x86-64 has _Float16, whose conversion from double (libgcc's soft-fp
// __truncdfhf2) rounds once, to nearest even: ours must agree on every input.
TEST(RoundToHalf, AgreesWithFloat16) {
  std::uint64_t state = 0x9E3779B97F4A7C15u;
  auto next = [&] {
    state = state * 6364136223846793005u + 1442695040888963407u;
    return state;
  };
  int checked = 0;
  for (int i = 0; i < 200000; ++i) {
    // Uniform significands over exponents 2^-30 .. 2^17, both signs;
    // ~1/8 of the values are ties: halfway between two neighbours (normal range).
    std::uint64_t r = next();
    const int exponent = static_cast<int>(r % 48) - 30;
    double x = std::ldexp(1.0 + static_cast<double>(next() >> 12) * two_to(-52), exponent);
    if ((r >> 8) % 8 == 0) x = std::ldexp(std::round(std::ldexp(x, 10 - exponent)) + 0.5, exponent - 10);
    if ((r >> 12) % 2) x = -x;
    const double ours = round_to_half(x);
    const double theirs = static_cast<double>(static_cast<_Float16>(x));
    ASSERT_TRUE(ours == theirs || (std::isnan(ours) && std::isnan(theirs)))
        << std::hexfloat << x << " -> " << ours << " vs " << theirs;
    ++checked;
  }
  EXPECT_EQ(checked, 200000);
}
#endif

}  // namespace
}  // namespace phongc
