// values/held: the scene as each tier's shaders hold it, every rounding of
// it in one place, from the formats common/float_format.h gives the tier.
#include "values/held.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "reference/half.h"
#include "reference/reference.h"
#include "support/scenes.h"

namespace phongc {
namespace {

double as_float(double x) { return static_cast<double>(static_cast<float>(x)); }

TEST(Held, EachFormatRoundsOnceToItsNearest) {
  const double third = 1.0 / 3;
  EXPECT_EQ(rounded_into(third, kBinary64), third);
  EXPECT_EQ(rounded_into(third, kBinary32), as_float(third));
  EXPECT_EQ(rounded_into(third, kBinary16), round_to_half(third));
  // Straight from double: 1 + 2^-11 + 2^-30 is above the binary16 tie at
  // 1 + 2^-11 and rounds up; through float it would tie and go to even, 1.
  const double above_tie = 1 + 0x1p-11 + 0x1p-30;
  EXPECT_EQ(rounded_into(above_tie, kBinary16), 1 + 0x1p-10);
  EXPECT_EQ(rounded_into(1e39, kBinary32), std::numeric_limits<double>::infinity());
  EXPECT_EQ(rounded_into(70000.0, kBinary16), std::numeric_limits<double>::infinity());
}

// Constants, positions and sums in the tier's constants format; the
// specular power's exponent in its geometry's (binary16 for fp16).
TEST(Held, EachTierHoldsItsConstantsAndItsExponent) {
  Scene s = test::one_directional_light();
  s.ambient = {0.1, 1.0 / 3, 0.7};
  s.material.shininess = 100.3;
  const Scene fp64 = held_by(s, Precision::Fp64);
  EXPECT_EQ(fp64.ambient, s.ambient);
  EXPECT_EQ(fp64.material.shininess, 100.3);
  for (Precision tier : {Precision::Fp32, Precision::Fp16}) {
    const Scene held = held_by(s, tier);
    EXPECT_EQ(held.ambient, (Rgb{as_float(0.1), as_float(1.0 / 3), as_float(0.7)}));
    EXPECT_EQ(held.directional_lights[0].direction, rounded_into(s, kBinary32).directional_lights[0].direction);
  }
  EXPECT_EQ(held_by(s, Precision::Fp32).material.shininess, as_float(100.3));
  EXPECT_EQ(held_by(s, Precision::Fp16).material.shininess, 100.3125);  // Spacing 2^-4 in [64, 128).
}

TEST(Held, Binary16RoundsEveryValueOfTheScene) {
  Scene s = test::one_directional_light();
  s.ambient = {0.1, 1.0 / 3, 0.5};
  s.camera = {0.1, 2, 100000};
  s.material.ambient = test::rgb(0.1, 0.2, 0.3);
  s.material.shininess = 100.3;
  s.material.color = Rgb{0.1, 1, 0.3};
  s.directional_lights[0].direction = {0.1, 0, -1};
  s.directional_lights[0].ambient = {1e-8, 0, 0};
  s.point_lights.push_back({{0.1, 70000, -0.3}, {0.1, 0.1, 0.1}, {2049, 1, 1}, {0.3, 0.3, 0.3}});
  const Scene h = rounded_into(s, kBinary16);
  EXPECT_EQ(h.name, s.name);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(h.ambient, (Rgb{0.0999755859375, 0.333251953125, 0.5}));
  EXPECT_EQ(h.camera, (Vec3{0.0999755859375, 2, inf}));
  EXPECT_EQ(h.material.ambient.value, (Rgb{0.0999755859375, round_to_half(0.2), round_to_half(0.3)}));
  EXPECT_TRUE(h.material.ambient.rgb);
  EXPECT_EQ(h.material.diffuse.value, (Rgb{0.5, 0.5, 0.5}));
  EXPECT_EQ(h.material.shininess, 100.3125);  // Spacing 2^-4 in [64, 128): 1604.8 -> 1605.
  EXPECT_EQ(std::get<Rgb>(h.material.color), (Rgb{0.0999755859375, 1, round_to_half(0.3)}));
  EXPECT_EQ(h.directional_lights[0].direction, (Vec3{0.0999755859375, 0, -1}));
  EXPECT_EQ(h.directional_lights[0].ambient, (Rgb{0, 0, 0}));
  EXPECT_EQ(h.point_lights[0].position, (Vec3{0.0999755859375, inf, round_to_half(-0.3)}));
  EXPECT_EQ(h.point_lights[0].diffuse, (Rgb{2048, 1, 1}));
  EXPECT_EQ(h.point_lights[0].specular, (Rgb{round_to_half(0.3), round_to_half(0.3), round_to_half(0.3)}));
  // Nothing crashes on the infinities; the reference is whatever they give.
  (void)reference::shade<double>(h, {0, 0, 0}, {0, 0, 1}, {1, 1, 1});
  // Values already in binary16 are kept.
  const Scene exact = test::one_directional_light();
  const Scene again = rounded_into(rounded_into(s, kBinary16), kBinary16);
  EXPECT_EQ(again.camera, h.camera);
  EXPECT_EQ(rounded_into(exact, kBinary16).material.diffuse.value, exact.material.diffuse.value);
  EXPECT_EQ(rounded_into(exact, kBinary16).directional_lights[0].specular, exact.directional_lights[0].specular);
}

}  // namespace
}  // namespace phongc
