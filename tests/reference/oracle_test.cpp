// The 113-bit oracle against values known exactly, against the double
// reference, and where double is measurably worse than it.
#include "reference/oracle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include <boost/math/constants/constants.hpp>

#include "reference/reference.h"
#include "support/scenes.h"

namespace phongc {
namespace {

using reference::OracleReal;
using reference::Vec;
using test::one_directional_light;
using test::rgb;
using test::scalar;

const Vec<double> kOrigin{0, 0, 0};
const Vec<double> kUp{0, 0, 1};
const Vec<double> kWhite{1, 1, 1};

// 2^-112: an ulp of OracleReal at 1, so a few of them are "exact at 113 bits".
const OracleReal kQuadUlp = ldexp(OracleReal(1), -112);

Vec<OracleReal> widen(const Vec<double>& v) { return {OracleReal(v[0]), OracleReal(v[1]), OracleReal(v[2])}; }

Vec<OracleReal> oracle(const Scene& s, const Vec<double>& p, const Vec<double>& n, const Vec<double>& texel) {
  return reference::shade<OracleReal>(s, widen(p), widen(n), widen(texel));
}

// A scene whose every value is a short binary fraction, so that where the
// geometry is exact (axis-aligned) the model's answer is exactly representable.
Scene dyadic_scene() {
  Scene s = one_directional_light();
  s.ambient = {0.25, 0.25, 0.25};
  s.material.ambient = scalar(0.5);
  s.material.diffuse = scalar(0.5);
  s.material.specular = scalar(0.25);
  s.material.shininess = 2;
  s.directional_lights[0].diffuse = {1, 1, 1};
  s.directional_lights[0].specular = {2, 2, 2};
  return s;
}

void expect_exactly(const Vec<OracleReal>& actual, const Vec<double>& expected) {
  for (int c = 0; c < 3; ++c)
    EXPECT_TRUE(actual[c] == OracleReal(expected[c])) << "channel " << c << ": " << actual[c].str(40);
}

// The cases of reference_test.cpp: the oracle, rounded to double, agrees with
// the double reference (and the hand-computed value) to ~1e-15 relative.
TEST(Oracle, AgreesWithTheDoubleReferenceOnTheHandComputedCases) {
  struct Case {
    const char* name;
    Scene scene;
    Vec<double> position, normal, texel, expected;
    bool hand_computed = true;
  };
  std::vector<Case> cases;
  cases.push_back({"head on", one_directional_light(), kOrigin, kUp, kWhite, {1.02, 1.02, 1.02}});
  {
    Scene s = one_directional_light();
    s.directional_lights[0].direction = {-1, 0, -1};
    const double e = 0.02 + 0.5 / std::sqrt(2.0) + 0.25 * 0.5 * 2;
    cases.push_back({"oblique", s, kOrigin, kUp, kWhite, {e, e, e}});
  }
  {
    Scene s = one_directional_light();
    s.directional_lights[0].direction = {0, 0, -7};
    cases.push_back({"unnormalised", s, kOrigin, {0, 0, 0.001}, kWhite, {1.02, 1.02, 1.02}});
  }
  {
    Scene s = one_directional_light();
    s.directional_lights[0].direction = {0, 0, 1};
    cases.push_back({"behind", s, kOrigin, kUp, kWhite, {0.02, 0.02, 0.02}});
    s.material.shininess = 0;
    cases.push_back({"0^0", s, kOrigin, kUp, kWhite, {0.52, 0.52, 0.52}});
  }
  {
    Scene s = one_directional_light();
    s.directional_lights.clear();
    s.point_lights.push_back({{0, 0, 2}, {0.05, 0.05, 0.05}, {4, 4, 4}, {0, 0, 0}});
    cases.push_back({"attenuated", s, kOrigin, kUp, kWhite, {0.53, 0.53, 0.53}});
    s.point_lights[0] = {{0, 0, 0.5}, {0, 0, 0}, {4, 4, 4}, {0, 0, 0}};
    cases.push_back({"closer than one", s, kOrigin, kUp, kWhite, {2.02, 2.02, 2.02}});
    s.point_lights[0] = {{0, 0, 0}, {0, 0, 0}, {4, 4, 4}, {1, 1, 1}};
    cases.push_back({"light on the point", s, kOrigin, kUp, kWhite, {0.02, 0.02, 0.02}});
  }
  {
    Scene s = one_directional_light();
    s.material.diffuse = rgb(0.5, 0.25, 0);
    s.material.color = Rgb{0, 0, 0};
    cases.push_back({"rgb material", s, kOrigin, kUp, kWhite, {1.02, 0.77, 0.52}});
  }
  {
    Scene s = one_directional_light();
    s.material.color = Rgb{1, 0.5, 0};
    cases.push_back({"constant colour", s, kOrigin, kUp, kWhite, {1.02, 0.51, 0}});
    s.material.color = TextureColor{3};
    cases.push_back({"texel", s, kOrigin, kUp, {0.5, 1, 0.25}, {0.51, 1.02, 0.255}});
  }
  cases.push_back({"zero normal", one_directional_light(), kOrigin, {0, 0, 0}, kWhite, {0.02, 0.02, 0.02}});
  cases.push_back({"camera on the point", one_directional_light(), {0, 0, 5}, kUp, kWhite, {0.52, 0.52, 0.52}});
  {
    Scene s = one_directional_light();
    s.directional_lights[0].direction = {-0.3, 0.2, -1};
    s.point_lights.push_back({{1, -2, 3}, {0.01, 0.02, 0.03}, {3, 2, 1}, {1, 2, 3}});
    s.material.shininess = 7.5;
    cases.push_back({"general", s, {0.1, 0.2, 0}, {0.1, -0.2, 1}, kWhite, {}, false});
  }
  for (const Case& c : cases) {
    const Vec<OracleReal> q = oracle(c.scene, c.position, c.normal, c.texel);
    const Vec<double> d = reference::shade(c.scene, c.position, c.normal, c.texel);
    for (int ch = 0; ch < 3; ++ch) {
      const double o = q[ch].convert_to<double>();
      // Double's own rounding: a few ulp on the short hand-computed cases, a few more
      // on the general point (7 ulp there: normalisations and a fractional pow).
      EXPECT_LE(std::abs(o - d[ch]), (c.hand_computed ? 1e-15 : 1e-14) * std::abs(o)) << c.name << " channel " << ch;
      if (c.hand_computed) {
        EXPECT_NEAR(o, c.expected[ch], 1e-15) << c.name << " channel " << ch;
      }
    }
  }
}

TEST(Oracle, AxisAlignedDyadicScenesGiveTheExactAnswer) {
  Scene s = dyadic_scene();
  // a = 0.25: 0.5*0.25 + 0.5*1*1 + 0.25*1^2*2.
  expect_exactly(oracle(s, kOrigin, kUp, kWhite), {1.125, 1.125, 1.125});
  expect_exactly(oracle(s, kOrigin, {0, 0, 3}, kWhite), {1.125, 1.125, 1.125});
  // Zero normal: ambient only. Camera on the point: no specular (V = 0, 0^2 = 0).
  expect_exactly(oracle(s, kOrigin, {0, 0, 0}, kWhite), {0.125, 0.125, 0.125});
  expect_exactly(oracle(s, s.camera, kUp, kWhite), {0.625, 0.625, 0.625});
  // Point light at distance 2 with l_d = 4: 0.5*4/4; on the point: nothing.
  s.directional_lights.clear();
  s.point_lights.push_back({{0, 0, 2}, {0, 0, 0}, {4, 4, 4}, {0, 0, 0}});
  expect_exactly(oracle(s, kOrigin, kUp, kWhite), {0.625, 0.625, 0.625});
  s.point_lights[0].position = {0, 0, 0};
  s.point_lights[0].specular = {1, 1, 1};
  expect_exactly(oracle(s, kOrigin, kUp, kWhite), {0.125, 0.125, 0.125});
}

TEST(Oracle, IrrationalGeometryIsRightToAFewUlpsOf113Bits) {
  // 45 degrees: S.N = R.V = 1/sqrt2. Diffuse only: 1/sqrt2; specular only, alpha = 2: exactly 0.5.
  Scene s = dyadic_scene();
  s.ambient = {0, 0, 0};
  s.material.specular = scalar(0);
  s.material.diffuse = scalar(1);
  s.directional_lights[0].direction = {-1, 0, -1};
  const OracleReal inv_sqrt2 = boost::math::constants::half_root_two<OracleReal>();
  for (const OracleReal& c : oracle(s, kOrigin, kUp, kWhite)) EXPECT_LE(abs(c - inv_sqrt2), 4 * kQuadUlp);
  s.material.diffuse = scalar(0);
  s.material.specular = scalar(0.5);
  for (const OracleReal& c : oracle(s, kOrigin, kUp, kWhite)) EXPECT_LE(abs(c - 0.5), 4 * kQuadUlp);
  // Rounded to double that is 0.5 exactly.
  const auto colors = reference::oracle_colors(s, {{{0, 0, 0}, {0, 0, 1}, {1, 1, 1}}});
  ASSERT_EQ(colors.size(), 1u);
  for (double c : colors[0]) EXPECT_EQ(c, 0.5);
}

TEST(Oracle, ZeroToTheZeroIsOneAt113Bits) {
  using reference::detail::power;
  EXPECT_TRUE(power(OracleReal(0), OracleReal(0)) == 1);
  EXPECT_TRUE(power(OracleReal(0.75), OracleReal(0)) == 1);
  EXPECT_TRUE(power(OracleReal(0), OracleReal(2)) == 0);
  EXPECT_TRUE(power(OracleReal(0), OracleReal(0.5)) == 0);
  EXPECT_TRUE(power(OracleReal(0), OracleReal(1e-30)) == 0);
  EXPECT_TRUE(power(OracleReal(1), OracleReal(1e30)) == 1);
  EXPECT_TRUE(power(OracleReal(0.5), OracleReal(2)) == 0.25);
  EXPECT_LE(abs(power(OracleReal(0.25), OracleReal(0.5)) - 0.5), kQuadUlp);
  // In the model: the light is behind (R.V = -1), alpha = 0, so the specular factor is 1.
  Scene s = dyadic_scene();
  s.directional_lights[0].direction = {0, 0, 1};
  s.material.shininess = 0;
  expect_exactly(oracle(s, kOrigin, kUp, kWhite), {0.625, 0.625, 0.625});  // 0.125 + 0.25*1*2.
  // Camera on the point: V = 0, R.V = 0, 0^0 = 1 still.
  s.directional_lights[0].direction = {0, 0, -1};
  expect_exactly(oracle(s, s.camera, kUp, kWhite), {1.125, 1.125, 1.125});
}

TEST(Oracle, LengthNeitherOverflowsNorUnderflows) {
  using reference::detail::length;
  const OracleReal sqrt3 = boost::math::constants::root_three<OracleReal>();
  for (int exponent : {16380, 0, -16300}) {  // 2^16380 squared overflows even OracleReal, 2^-16300 underflows.
    const OracleReal big = ldexp(OracleReal(1), exponent);
    const OracleReal l = length(Vec<OracleReal>{big, -big, big});
    EXPECT_LE(abs(l / big - sqrt3), 4 * kQuadUlp) << exponent;
  }
  EXPECT_TRUE(length(Vec<OracleReal>{0, 0, 0}) == 0);
  EXPECT_TRUE(length(Vec<OracleReal>{3, 0, -4}) == 5);
  const OracleReal inf = std::numeric_limits<OracleReal>::infinity();
  EXPECT_TRUE(isinf(length(Vec<OracleReal>{1, inf, 0})));
  EXPECT_TRUE(isinf(length(Vec<OracleReal>{std::numeric_limits<OracleReal>::quiet_NaN(), -inf, 0})));
  EXPECT_TRUE(isnan(length(Vec<OracleReal>{std::numeric_limits<OracleReal>::quiet_NaN(), 1, 0})));
  // normalize keeps the zero vector zero.
  for (const OracleReal& c : reference::detail::normalize(Vec<OracleReal>{0, 0, 0})) EXPECT_TRUE(c == 0);
}

TEST(Oracle, SquareRootIsWithinAnUlpOfBoosts) {
  using reference::detail::square_root;
  for (double s : {0.25, 0.3, 0.5, 1.0 / 3, 1.0, 1.5, 2.0, 2.75, 3.0}) {
    const OracleReal x = OracleReal(s) / 3 + OracleReal(s) * 2 / 3;  // s with 113-bit noise in its last bits.
    const OracleReal ours = square_root(x), boosts = sqrt(x);
    EXPECT_LE(abs(ours - boosts), ldexp(boosts, -112)) << s;
  }
  EXPECT_TRUE(square_root(OracleReal(4)) == 2);
  EXPECT_TRUE(square_root(OracleReal(0)) == 0);
}

TEST(Oracle, ConversionToDoubleRoundsToNearestEven) {
  const OracleReal one(1);
  auto to_double = [](const OracleReal& x) { return x.convert_to<double>(); };
  EXPECT_EQ(to_double(one + ldexp(one, -53)), 1.0);                                          // Tie: to the even 1.
  EXPECT_EQ(to_double(one + 3 * ldexp(one, -53)), 1 + std::ldexp(1.0, -51));                 // Tie: to the even side.
  EXPECT_EQ(to_double(one + ldexp(one, -53) + ldexp(one, -100)), 1 + std::ldexp(1.0, -52));  // Above the tie.
  EXPECT_EQ(to_double(one - ldexp(one, -54) - ldexp(one, -100)), 1 - std::ldexp(1.0, -53));  // Below 1.
  EXPECT_EQ(to_double(-(one + ldexp(one, -53) + ldexp(one, -100))), -(1 + std::ldexp(1.0, -52)));
}

TEST(Oracle, ColorsAreTheOracleRoundedToDoubleForEverySample) {
  Scene s = one_directional_light();
  s.directional_lights[0].direction = {-0.3, 0.2, -1};
  s.point_lights.push_back({{1, -2, 3}, {0.01, 0.02, 0.03}, {3, 2, 1}, {1, 2, 3}});
  s.material.shininess = 5;
  s.material.color = TextureColor{0};
  std::vector<Sample> samples;
  for (int i = 0; i < 64; ++i) {
    const float t = static_cast<float>(i) / 16;
    samples.push_back({{std::cos(t), std::sin(t), 0.25f * t}, {std::cos(t), std::sin(t), 1}, {t / 4, 1 - t / 4, 0.5f}});
  }
  samples.push_back({{1, -2, 3}, {0, 0, 1}, {1, 1, 1}});  // On the point light.
  samples.push_back({{0, 0, 0}, {0, 0, 0}, {1, 1, 1}});   // Zero normal.
  const auto colors = reference::oracle_colors(s, samples);
  const auto doubles = reference::shade_all<double>(s, samples);
  ASSERT_EQ(colors.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& p = samples[i];
    const Vec<OracleReal> q =
        reference::shade<OracleReal>(s, {p.position[0], p.position[1], p.position[2]},
                                     {p.normal[0], p.normal[1], p.normal[2]}, {p.color[0], p.color[1], p.color[2]});
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(colors[i][c], q[c].convert_to<double>()) << i;
      EXPECT_NEAR(colors[i][c], doubles[i][c], 1e-14 * std::abs(colors[i][c])) << i;
      EXPECT_TRUE(std::isfinite(colors[i][c])) << i;
    }
  }
}

// (R.V)^alpha with alpha = 1e6 near the highlight multiplies the relative error
// of R.V, some 1e-16 in double, by 1e6: double's answer is off by ~1e-10
// relative, long double's (64-bit significand) by ~1e-13, the oracle's by ~1e-28.
// The maximum over 64 points makes this robust: the errors are not luck.
TEST(Oracle, DoubleIsMeasurablyWorseThanTheOracleUnderAHugeShininess) {
  if constexpr (std::numeric_limits<long double>::digits <= std::numeric_limits<double>::digits)
    GTEST_SKIP() << "long double is double here";
  Scene s = one_directional_light();  // S = R = +z, camera at (0, 0, 5).
  s.ambient = {0, 0, 0};
  s.material.diffuse = scalar(0);
  s.material.shininess = 1e6;
  double worst_double = 0, worst_long_double = 0;
  for (int i = 0; i < 64; ++i) {
    // R.V = 5 / sqrt(x^2 + 25) ~ 1 - x^2/50: from 1 - 2e-8 to 1 - 2e-6, specular e^-0.02 to e^-2.
    const float x = 0.001f + 0.009f * static_cast<float>(i) / 63;
    const Vec<OracleReal> q = reference::shade<OracleReal>(s, {x, 0, 0}, {0, 0, 1}, {1, 1, 1});
    const Vec<double> d = reference::shade<double>(s, {x, 0, 0}, {0, 0, 1}, {1, 1, 1});
    const Vec<long double> l = reference::shade<long double>(s, {x, 0, 0}, {0, 0, 1}, {1, 1, 1});
    ASSERT_GT(q[0], 0.05);
    worst_double = std::max(worst_double, abs((OracleReal(d[0]) - q[0]) / q[0]).convert_to<double>());
    worst_long_double = std::max(worst_long_double, abs((OracleReal(l[0]) - q[0]) / q[0]).convert_to<double>());
  }
  EXPECT_GT(worst_double, 1e-12);
  EXPECT_LT(worst_long_double, worst_double / 50);
  char text[100];
  std::snprintf(text, sizeof text, "double %.3g, long double %.3g", worst_double, worst_long_double);
  RecordProperty("worst_relative_error", text);
}

}  // namespace
}  // namespace phongc
