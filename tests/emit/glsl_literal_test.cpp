#include "emit/glsl_literal.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cstdlib>

namespace phongc {
namespace {

TEST(GlslFloat, IntegersGetADecimalPoint) {
  EXPECT_EQ(glsl_float(1), "1.0");
  EXPECT_EQ(glsl_float(0), "0.0");
  EXPECT_EQ(glsl_float(-3), "-3.0");
  EXPECT_EQ(glsl_float(-0.0), "-0.0");
}

TEST(GlslFloat, ShortestTextOfTheNearestFloat) {
  EXPECT_EQ(glsl_float(0.1), "0.1");
  EXPECT_EQ(glsl_float(0.7), "0.7");
  EXPECT_EQ(glsl_float(1.0 / 3.0), "0.33333334");
  EXPECT_EQ(glsl_float(1e20), "1e+20");
  EXPECT_EQ(glsl_float(1e-30), "1e-30");
  EXPECT_EQ(glsl_float(FLT_MAX), "3.4028235e+38");
}

TEST(GlslFloat, ReadsBackAsExactlyTheSameFloat) {
  for (double v : {0.1, 1.0 / 3.0, 2.718281828459045, 1e-38, 1.17549435e-38, 123456789.0, 6.02214076e23}) {
    const std::string text = glsl_float(v);
    EXPECT_EQ(std::strtof(text.c_str(), nullptr), static_cast<float>(v)) << text;
  }
}

TEST(GlslVec3, CollapsesEqualComponents) {
  EXPECT_EQ(glsl_vec3({0.5, 0.5, 0.5}), "vec3(0.5)");
  EXPECT_EQ(glsl_vec3({1, 0.5, 0.25}), "vec3(1.0, 0.5, 0.25)");
}

}  // namespace
}  // namespace phongc

namespace phongc {
namespace {

TEST(GlslLiteral, DoublesKeepEveryDigitAndTheirSuffix) {
  EXPECT_EQ(glsl_literal(0.1, LiteralType::Double), "0.1LF");
  EXPECT_EQ(glsl_literal(1, LiteralType::Double), "1.0LF");
  EXPECT_EQ(glsl_literal(1.0 / 3.0, LiteralType::Double), "0.3333333333333333LF");
  EXPECT_EQ(glsl_literal(1e300, LiteralType::Double), "1e+300LF");
  EXPECT_EQ(glsl_vector({0.5, 0.5, 0.5}, LiteralType::Double), "dvec3(0.5LF)");
}

TEST(GlslLiteral, HalvesAreWrittenAsTheFloatWithTheHalfSuffix) {
  EXPECT_EQ(glsl_literal(0.5, LiteralType::Half), "0.5HF");
  EXPECT_EQ(glsl_literal(2, LiteralType::Half), "2.0HF");
  EXPECT_EQ(glsl_vector({1, 0, 0}, LiteralType::Half), "f16vec3(1.0HF, 0.0HF, 0.0HF)");
}

}  // namespace
}  // namespace phongc
