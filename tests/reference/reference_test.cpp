// The reference against values computed by hand from the model.
#include "reference/reference.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/scenes.h"

namespace phongc {
namespace {

using reference::Vec;
using test::one_directional_light;
using test::rgb;
using test::scalar;

const Vec<double> kOrigin{0, 0, 0};
const Vec<double> kUp{0, 0, 1};
const Vec<double> kWhite{1, 1, 1};

// Exact up to a few ulp of double: every expected value below is a short
// decimal or a simple surd.
constexpr double kExact = 1e-15;

void expect_color(const Vec<double>& actual, const Vec<double>& expected) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], kExact) << "channel " << c;
}

TEST(Reference, HeadOnDirectionalLightGivesEveryTermInFull) {
  // S = N = R = V = +z: S.N = R.V = 1. I = 0.2*0.1 + 0.5*1 + 0.25*1^2*2.
  expect_color(reference::shade(one_directional_light(), kOrigin, kUp, kWhite), {1.02, 1.02, 1.02});
}

TEST(Reference, ObliqueLightFollowsCosineAndMirrorDirection) {
  Scene s = one_directional_light();
  s.directional_lights[0].direction = {-1, 0, -1};  // S = (1, 0, 1)/sqrt2: S.N = 1/sqrt2.
  // R = 2 (S.N) N - S = (-1, 0, 1)/sqrt2, V = +z: R.V = 1/sqrt2, ^2 = 0.5.
  const double expected = 0.02 + 0.5 / std::sqrt(2.0) + 0.25 * 0.5 * 2;
  expect_color(reference::shade(s, kOrigin, kUp, kWhite), {expected, expected, expected});
}

TEST(Reference, UnnormalisedInputsAreNormalised) {
  Scene s = one_directional_light();
  s.directional_lights[0].direction = {0, 0, -7};
  expect_color(reference::shade(s, kOrigin, {0, 0, 0.001}, kWhite), {1.02, 1.02, 1.02});
}

TEST(Reference, LightBehindTheSurfaceGivesNoDiffuse) {
  Scene s = one_directional_light();
  s.directional_lights[0].direction = {0, 0, 1};  // S = -z, S.N = -1, R = -z, R.V = -1.
  expect_color(reference::shade(s, kOrigin, kUp, kWhite), {0.02, 0.02, 0.02});
}

TEST(Reference, ShininessZeroMakesTheSpecularFactorOneEvenWhereRdotVIsNegative) {
  Scene s = one_directional_light();
  s.material.shininess = 0;
  s.directional_lights[0].direction = {0, 0, 1};  // max(R.V, 0) = 0, and 0^0 = 1.
  expect_color(reference::shade(s, kOrigin, kUp, kWhite), {0.52, 0.52, 0.52});
}

TEST(Reference, PointLightIsAttenuatedByDistanceSquared) {
  Scene s = one_directional_light();
  s.directional_lights.clear();
  s.point_lights.push_back({{0, 0, 2}, {0.05, 0.05, 0.05}, {4, 4, 4}, {0, 0, 0}});
  // a = 0.1 + 0.05; S = +z; r^2 = 4: 0.2*0.15 + 0.5*4/4.
  expect_color(reference::shade(s, kOrigin, kUp, kWhite), {0.53, 0.53, 0.53});
}

TEST(Reference, PointLightCloserThanOneIsNotAmplified) {
  Scene s = one_directional_light();
  s.directional_lights.clear();
  s.point_lights.push_back({{0, 0, 0.5}, {0, 0, 0}, {4, 4, 4}, {0, 0, 0}});
  expect_color(reference::shade(s, kOrigin, kUp, kWhite), {2.02, 2.02, 2.02});  // max(0.25, 1) = 1.
}

TEST(Reference, RgbMaterialIgnoresTheColour) {
  Scene s = one_directional_light();
  s.material.diffuse = rgb(0.5, 0.25, 0);
  s.material.color = Rgb{0, 0, 0};
  expect_color(reference::shade(s, kOrigin, kUp, kWhite), {1.02, 0.77, 0.52});
}

TEST(Reference, ScalarMaterialMultipliesByConstantColourOrTexel) {
  Scene s = one_directional_light();
  s.material.color = Rgb{1, 0.5, 0};
  expect_color(reference::shade(s, kOrigin, kUp, kWhite), {1.02, 0.51, 0});
  s.material.color = TextureColor{3};
  expect_color(reference::shade(s, kOrigin, kUp, Vec<double>{0.5, 1, 0.25}), {0.51, 1.02, 0.255});
}

TEST(Reference, ZeroNormalReceivesAmbientOnly) {
  expect_color(reference::shade(one_directional_light(), kOrigin, {0, 0, 0}, kWhite), {0.02, 0.02, 0.02});
}

TEST(Reference, CameraOnTheSurfacePointGivesNoSpecular) {
  Scene s = one_directional_light();
  expect_color(reference::shade(s, s.camera, kUp, kWhite), {0.52, 0.52, 0.52});  // V = 0: R.V = 0, 0^2 = 0.
}

TEST(Reference, PointLightOnTheSurfacePointGivesNoDiffuseOrSpecular) {
  Scene s = one_directional_light();
  s.directional_lights.clear();
  s.point_lights.push_back({{0, 0, 0}, {0, 0, 0}, {4, 4, 4}, {1, 1, 1}});
  expect_color(reference::shade(s, kOrigin, kUp, kWhite), {0.02, 0.02, 0.02});  // S = 0: S.N = R.V = 0.
}

TEST(Reference, PrecisionsAgreeOnAnOrdinaryPoint) {
  Scene s = one_directional_light();
  s.directional_lights[0].direction = {-0.3, 0.2, -1};
  const auto f = reference::shade<float>(s, {0.1f, 0.2f, 0}, {0, 0, 1}, {1, 1, 1});
  const auto d = reference::shade<double>(s, {0.1, 0.2, 0}, kUp, kWhite);
  const auto l = reference::shade<long double>(s, {0.1L, 0.2L, 0}, {0, 0, 1}, {1, 1, 1});
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(f[c], d[c], 1e-6);  // A few float ulp.
    EXPECT_NEAR(static_cast<double>(l[c]), d[c], 1e-15);
  }
}

}  // namespace
}  // namespace phongc
