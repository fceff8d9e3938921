// The hard cases, each on every tier that accepts it: the output is finite,
// lies inside its propagated bound around the 113-bit oracle, and does what
// docs/accuracy.md says it does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "pipeline/pipeline.h"
#include "support/runner.h"

namespace phongc {
namespace {

struct Case {
  const char* name;
  Scene scene;
  std::vector<Sample> samples;
  // Checks the shader's colours (and the oracle's) beyond finite-and-in-bound.
  std::function<void(const Verification&, Precision)> expect;
};

Coefficient scalar(double v) { return {{v, v, v}, false, true}; }

Scene base() {
  Scene s;
  s.name = "hard";
  s.camera = {0, 0, 5};
  s.material.diffuse = scalar(1);
  s.material.specular = scalar(1);
  s.material.shininess = 8;
  return s;
}

Sample at_origin(std::array<float, 3> normal = {0, 0, 1}) { return {{0, 0, 0}, normal, {1, 1, 1}}; }

void near(double actual, double expected, double relative, const char* what) {
  EXPECT_NEAR(actual, expected, relative * std::abs(expected) + 1e-30) << what;
}

std::vector<Case> corpus() {
  std::vector<Case> cases;
  {  // Light behind the surface, camera where R.V = 1: the model has no S.N > 0 gate on specular.
    Scene s = base();
    s.material.diffuse = scalar(0);
    s.directional_lights.push_back({{-0.6, 0, 0.8}, {}, {1, 1, 1}, {1, 1, 1}});  // S = (0.6, 0, -0.8).
    s.camera = {-3, 0, -4};                                                      // V = R = (-0.6, 0, -0.8).
    cases.push_back({"behind_light_full_highlight", s, {at_origin()}, [](const Verification& v, Precision) {
                       near(v.reference[0][0], 1, 1e-6, "oracle");
                       near(v.colors[0][0], 1, 2e-2, "shader");
                     }});
  }
  {  // R.V < 0: max(R.V, 0) = 0 (lavapipe's pow of a negative is NaN).
    Scene s = base();
    s.material.diffuse = scalar(0);
    s.directional_lights.push_back({{0, 0, -1}, {}, {1, 1, 1}, {1, 1, 1}});
    s.camera = {0, 0, -5};
    cases.push_back(
        {"rv_negative", s, {at_origin()}, [](const Verification& v, Precision) { EXPECT_EQ(v.colors[0][0], 0); }});
  }
  {  // Shininess 0 where R.V = 0: 0^0 = 1 (lavapipe's pow(0, 0) is 0).
    Scene s = base();
    s.material.diffuse = scalar(0);
    s.material.shininess = 0;
    s.directional_lights.push_back({{0, 0, -1}, {}, {1, 1, 1}, {1, 1, 1}});
    s.camera = {5, 0, 0};  // V is perpendicular to R = +z.
    cases.push_back(
        {"shininess0_rv0", s, {at_origin()}, [](const Verification& v, Precision) { EXPECT_EQ(v.colors[0][0], 1); }});
  }
  {  // Shininess 1e-3: x^0.001 is near 1 for any x > 0 and 0 at 0.
    Scene s = base();
    s.material.shininess = 1e-3;
    s.directional_lights.push_back({{-1, 0, -1}, {}, {1, 1, 1}, {1, 1, 1}});
    cases.push_back({"shininess_one_thousandth", s, {at_origin(), at_origin({0, 0.5f, 1})}, {}});
  }
  {  // R = V exactly at shininess 1e4.
    Scene s = base();
    s.material.diffuse = scalar(0);
    s.material.shininess = 1e4;
    s.directional_lights.push_back({{0, 0, -1}, {}, {1, 1, 1}, {1, 1, 1}});
    cases.push_back({"r_equals_v_1e4", s, {at_origin()}, [](const Verification& v, Precision) {
                       near(v.colors[0][0], 1, 1e-3, "full highlight");
                     }});
  }
  {  // Grazing light, S.N = +-1e-8.
    Scene s = base();
    s.material.specular = scalar(0);
    s.directional_lights.push_back({{1, 0, -1e-8}, {}, {1, 1, 1}, {}});
    s.directional_lights.push_back({{1, 0, 1e-8}, {}, {1, 1, 1}, {}});
    cases.push_back(
        {"grazing", s, {at_origin()}, [](const Verification& v, Precision) { EXPECT_LE(v.colors[0][0], 1e-3); }});
  }
  {  // A point light on the surface point: S = 0, no diffuse or specular (shininess > 0).
    Scene s = base();
    s.ambient = {0.5, 0.5, 0.5};
    s.material.ambient = scalar(1);
    s.point_lights.push_back({{0.25, 0.5, 0}, {}, {1, 1, 1}, {1, 1, 1}});
    cases.push_back({"point_light_on_the_point",
                     s,
                     {{{0.25f, 0.5f, 0}, {0, 0, 1}, {1, 1, 1}}},
                     [](const Verification& v, Precision) { EXPECT_EQ(v.colors[0][0], 0.5); }});
  }
  {  // A point light 1e-20 away (no amplification: max(r^2, 1)) and one 1e20 away.
    Scene s = base();
    s.material.specular = scalar(0);
    s.point_lights.push_back({{0, 0, 1e-20}, {}, {1, 1, 1}, {}});
    s.point_lights.push_back({{0, 0, 1e20}, {}, {1, 1, 1}, {}});
    cases.push_back({"near_and_far_point_lights", s, {at_origin()}, [](const Verification& v, Precision) {
                       near(v.colors[0][0], 1, 1e-2, "near light in full, far one ~0");
                     }});
  }
  {  // 3e38 at distance 1e20: r^2 overflows fp32, the contribution is 0.03.
    Scene s = base();
    s.material.specular = scalar(0);
    s.point_lights.push_back({{0, 0, 1e20}, {}, {3e38, 3e38, 3e38}, {}});
    cases.push_back({"huge_intensity_far_away", s, {at_origin()}, [](const Verification& v, Precision) {
                       near(v.colors[0][0], 0.03, 1e-2, "3e38 / 1e40");
                     }});
  }
  {  // Distance 300, intensity 1e5: both past fp16's 65504, the answer 1.11.
    Scene s = base();
    s.material.specular = scalar(0);
    s.point_lights.push_back({{0, 0, 300}, {}, {1e5, 1e5, 1e5}, {}});
    cases.push_back({"past_fp16_range", s, {at_origin()}, [](const Verification& v, Precision) {
                       near(v.colors[0][0], 1e5 / 9e4, 1e-2, "1e5 / 300^2");
                     }});
  }
  {  // Normals of length 1e-22 and 1e22: as a unit normal (a naive normalize gives 0 or NaN).
    Scene s = base();
    s.material.specular = scalar(0);
    s.directional_lights.push_back({{0, 0, -1}, {}, {1, 1, 1}, {}});
    cases.push_back({"extreme_normal_lengths",
                     s,
                     {at_origin({0, 0, 1e-22f}), at_origin({0, 0, 1e22f})},
                     [](const Verification& v, Precision) {
                       for (int i = 0; i < 2; ++i) near(v.colors[i][0], 1, 1e-2, "unit-normal answer");
                     }});
  }
  {  // A zero normal (ambient only) and the camera on the surface point (no specular).
    Scene s = base();
    s.ambient = {0.25, 0.25, 0.25};
    s.material.ambient = scalar(1);
    s.directional_lights.push_back({{0, 0, -1}, {}, {1, 1, 1}, {1, 1, 1}});
    cases.push_back({"zero_normal_and_camera_on_point",
                     s,
                     {at_origin({0, 0, 0}), {{0, 0, 5}, {0, 0, 1}, {1, 1, 1}}},
                     [](const Verification& v, Precision) {
                       EXPECT_EQ(v.colors[0][0], 0.25);
                       near(v.colors[1][0], 1.25, 1e-2, "ambient + diffuse, no specular");
                     }});
  }
  {  // Denormal material constants.
    Scene s = base();
    s.material.diffuse = scalar(1e-40);
    s.material.specular = scalar(1e-42);
    s.directional_lights.push_back({{0, 0, -1}, {}, {1, 1, 1}, {1, 1, 1}});
    cases.push_back({"denormal_constants", s, {at_origin()}, {}});
  }
  return cases;
}

class HardCase : public ::testing::TestWithParam<int> {};

TEST_P(HardCase, FiniteInsideItsBoundAndAsDocumented) {
  const Case c = corpus()[static_cast<std::size_t>(GetParam())];
  for (auto tier : {Precision::Fp16, Precision::Fp32, Precision::Fp64}) {
    auto plan = analyse(c.scene, {.precision = tier});
    if (!plan) continue;  // Refused for this tier with a located diagnostic.
    auto v = verify(c.scene, *plan, c.samples, test::runner(), BuildOptions{});
    ASSERT_TRUE(v.ok()) << c.name << " " << name(tier) << ": " << format(v.errors());
    EXPECT_EQ(v->comparison.non_finite, 0u) << c.name << " " << name(tier);
    EXPECT_EQ(v->bound.outside_bound, 0u)
        << c.name << " " << name(tier) << ": " << v->bound.worst_bound_ratio << " of bound";
    SCOPED_TRACE(std::string(c.name) + " " + std::string(name(tier)));
    if (c.expect) c.expect(*v, tier);
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, HardCase, ::testing::Range(0, static_cast<int>(corpus().size())),
                         [](const auto& info) { return std::string(corpus()[info.param].name); });

// 1000 lights of 1e-4 on an ambient of 1.0: the small terms are not lost,
// and another order of the same lights agrees within tolerance.
TEST(HardCases, ManySmallLightsOnALargeAmbient) {
  Scene s = base();
  s.ambient = {1, 1, 1};
  s.material.ambient = scalar(1);
  s.material.specular = scalar(0);
  for (int i = 0; i < 1000; ++i) {
    const double a = 0.001 * i;
    s.directional_lights.push_back({{std::sin(a), std::cos(a), -1}, {}, {1e-4, 1e-4, 1e-4}, {}});
  }
  Scene reversed = s;
  std::reverse(reversed.directional_lights.begin(), reversed.directional_lights.end());
  for (auto sum : {SumForm::Plain, SumForm::Compensated}) {
    std::array<double, 2> results{};
    int k = 0;
    for (const Scene* scene : {&s, &reversed}) {
      auto plan = analyse(*scene, {.sum = sum});
      ASSERT_TRUE(plan.ok());
      auto v = verify(*scene, *plan, {at_origin()}, test::runner(), BuildOptions{});
      ASSERT_TRUE(v.ok()) << format(v.errors());
      EXPECT_EQ(v->bound.outside_bound, 0u);
      EXPECT_TRUE(v->comparison.passed());
      EXPECT_GT(v->colors[0][0], 1.05);  // 1000 * 1e-4 * ~0.7 = ~0.07 on top of 1: not absorbed.
      results[k++] = v->colors[0][0];
    }
    EXPECT_NEAR(results[0], results[1], 1e-5) << "order";
  }
}

}  // namespace
}  // namespace phongc

namespace phongc {
namespace {

// The naive formulation as a baseline: plain normalisation turns the extreme
// normals the scaled form handles into garbage, so the corpus does catch it.
TEST(HardCases, NaiveNormalisationFailsTheExtremeNormals) {
  const auto all = corpus();
  const Case c = *std::find_if(all.begin(), all.end(),
                               [](const Case& x) { return std::string(x.name) == "extreme_normal_lengths"; });
  auto plan = analyse(c.scene, {.normalize = NormalizeForm::Plain});
  ASSERT_TRUE(plan.ok());
  auto v = verify(c.scene, *plan, c.samples, test::runner(), BuildOptions{});
  ASSERT_TRUE(v.ok());
  // Length 1e-22: dot(v, v) = 1e-44 is subnormal, 3 significant bits: 1%
  // off (measured 1.0097 for 1). Length 1e22: dot overflows, inversesqrt(inf)
  // = 0, the normal reads as zero: ambient only, 0 here, instead of 1.
  EXPECT_FALSE(v->comparison.passed());
  EXPECT_GT(std::abs(v->colors[0][0] - 1), 1e-3);
  EXPECT_LT(v->colors[1][0], 0.5);
}

}  // namespace
}  // namespace phongc
