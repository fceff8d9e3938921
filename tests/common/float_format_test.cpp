// The formats' facts, against the literal values of IEEE 754 (binary16 has no
// C++ type to check it against at compile time, as float_format.h does the
// other two), and the format each tier computes and holds its constants in.
#include "common/float_format.h"

#include <gtest/gtest.h>

#include <cmath>

namespace phongc {
namespace {

TEST(FloatFormat, Binary16IsIeee754sHalf) {
  EXPECT_EQ(kBinary16.significand_bits, 11);
  EXPECT_EQ(kBinary16.u, std::ldexp(1.0, -11));
  EXPECT_EQ(kBinary16.epsilon, std::ldexp(1.0, -10));
  EXPECT_EQ(kBinary16.min_normal, std::ldexp(1.0, -14));
  EXPECT_EQ(kBinary16.min_subnormal, std::ldexp(1.0, -24));
  EXPECT_EQ(kBinary16.max, 65504.0);
}

TEST(FloatFormat, UnitRoundoffIsHalfOfEpsilon) {
  for (const FloatFormat* f : {&kBinary16, &kBinary32, &kBinary64}) {
    EXPECT_EQ(f->u * 2, f->epsilon) << f->name;
    // The largest finite number is one ULP of the top binade short of 2^(max_exponent+1).
    EXPECT_EQ(f->max + std::ldexp(f->epsilon, f->max_exponent), 2 * std::ldexp(1.0, f->max_exponent)) << f->name;
  }
}

TEST(FloatFormat, EachTierComputesItsGeometryInItsOwnFormat) {
  EXPECT_EQ(format_of(Precision::Fp16), kBinary16);
  EXPECT_EQ(format_of(Precision::Fp32), kBinary32);
  EXPECT_EQ(format_of(Precision::Fp64), kBinary64);
  EXPECT_EQ(format_of(Precision::Fp32).name, "binary32");
}

TEST(FloatFormat, Fp16HoldsItsConstantsInBinary32) {
  EXPECT_EQ(constants_format_of(Precision::Fp16), kBinary32);
  EXPECT_EQ(constants_format_of(Precision::Fp32), kBinary32);
  EXPECT_EQ(constants_format_of(Precision::Fp64), kBinary64);
}

}  // namespace
}  // namespace phongc
