#include "analyse/plan.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "support/scenes.h"

namespace phongc {
namespace {

Plan plan_of(const Scene& scene) {
  auto plan = analyse(scene);
  EXPECT_TRUE(plan.ok()) << (plan.ok() ? "" : format(plan.errors()));
  return plan.ok() ? *plan : Plan{};
}

bool decided(const Plan& plan, const std::string& subject, const std::string& action) {
  return std::any_of(plan.decisions.begin(), plan.decisions.end(),
                     [&](const Decision& d) { return d.subject == subject && d.action == action; });
}

TEST(Analyse, FoldsAmbientOfSceneAndLightsIntoOneConstant) {
  Scene s = test::one_directional_light();
  s.directional_lights[0].ambient = {0.1, 0.2, 0.3};
  s.point_lights.push_back({{0, 0, 1}, {0.1, 0.1, 0.1}, {1, 1, 1}, {0, 0, 0}});
  s.material.color = Rgb{1, 0.5, 2};
  const Plan plan = plan_of(s);
  ASSERT_TRUE(plan.ambient);
  EXPECT_DOUBLE_EQ(plan.ambient->constant[0], 0.2 * 0.3 * 1);
  EXPECT_DOUBLE_EQ(plan.ambient->constant[1], 0.2 * 0.4 * 0.5);
  EXPECT_DOUBLE_EQ(plan.ambient->constant[2], 0.2 * 0.5 * 2);
  EXPECT_EQ(plan.color_source, ColorSource::Folded);
}

TEST(Analyse, PrecomputesTheUnitVectorTowardsADirectionalLight) {
  Scene s = test::one_directional_light();
  s.directional_lights[0].direction = {0, -3, -4};
  const Plan plan = plan_of(s);
  ASSERT_EQ(plan.directional.size(), 1u);
  EXPECT_DOUBLE_EQ(plan.directional[0].to_light[1], 0.6);
  EXPECT_DOUBLE_EQ(plan.directional[0].to_light[2], 0.8);
}

TEST(Analyse, ZeroSpecularMaterialDropsEverySpecularTerm) {
  Scene s = test::one_directional_light();
  s.material.specular = test::scalar(0);
  const Plan plan = plan_of(s);
  EXPECT_FALSE(plan.directional[0].specular);
  EXPECT_FALSE(plan.needs_view());
  EXPECT_TRUE(decided(plan, "specular", "dropped"));
}

TEST(Analyse, LightWithoutDiffuseOrSpecularIsDroppedButKeepsItsAmbient) {
  Scene s = test::one_directional_light();
  s.point_lights.push_back({{0, 0, 1}, {0.5, 0.5, 0.5}, {0, 0, 0}, {0, 0, 0}});
  const Plan plan = plan_of(s);
  EXPECT_TRUE(plan.point.empty());
  EXPECT_TRUE(decided(plan, "point light 0", "dropped"));
  EXPECT_DOUBLE_EQ(plan.ambient->constant[0], 0.2 * 0.6);
}

TEST(Analyse, RgbMaterialLeavesTheColourUnused) {
  Scene s = test::one_directional_light();
  s.material.diffuse = test::rgb(0.1, 0.2, 0.3);
  s.material.color = Rgb{0, 0, 0};  // Would zero everything if it were used.
  const Plan plan = plan_of(s);
  EXPECT_EQ(plan.color_source, ColorSource::Unused);
  EXPECT_DOUBLE_EQ(plan.directional[0].diffuse->constant[2], 0.3);
}

TEST(Analyse, ShininessZeroNeedsNoViewVector) {
  Scene s = test::one_directional_light();
  s.material.shininess = 0;
  const Plan plan = plan_of(s);
  EXPECT_EQ(plan.specular_power, SpecularPower::One);
  EXPECT_FALSE(plan.needs_view());
  EXPECT_TRUE(plan.directional[0].specular);
}

TEST(Analyse, RefusesConstantsBeyondFp32WithTheirPointer) {
  Scene s = test::one_directional_light();
  s.file = "s.json";
  s.locations["/directional_lights/0/diffuse"] = {7, 12};
  s.directional_lights[0].diffuse = {1e39, 1, 1};
  auto plan = analyse(s);
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(format(plan.errors()[0]),
            "s.json:7:12: error: /directional_lights/0/diffuse: m_d * l_d = (5e+38, 0.5, 0.5) does not fit in a "
            "32-bit float shader constant; allowed: at most 3.40282347e+38 [P1201]");
}

TEST(Analyse, RefusesScenesWhoseSumCanOverflowFp32) {
  Scene s = test::one_directional_light();
  s.directional_lights.push_back(s.directional_lights[0]);
  s.directional_lights[0].diffuse = s.directional_lights[1].diffuse = {6e38, 0, 0};
  auto plan = analyse(s);
  ASSERT_FALSE(plan.ok());
  EXPECT_NE(format(plan.errors()).find("beyond fp32"), std::string::npos) << format(plan.errors());
}

// The chain or pow loses about alpha u near the highlight: the stable form
// takes over at 128 of the tier's roundings in every tier (fp64 included),
// and in fp16 already at 2^-17 absolute.
TEST(Analyse, TheStablePowerStartsWhereTheCancellationIsLargeInEveryTier) {
  auto form = [](double alpha, Precision precision) {
    Scene s = test::one_directional_light();
    s.material.shininess = alpha;
    auto plan = analyse(s, {.precision = precision});
    EXPECT_TRUE(plan.ok()) << format(plan.errors());
    return plan->specular_power;
  };
  for (Precision tier : {Precision::Fp32, Precision::Fp64}) {
    EXPECT_EQ(form(127, tier), SpecularPower::Chain) << name(tier);
    EXPECT_EQ(form(128, tier), SpecularPower::Stable) << name(tier);
    EXPECT_EQ(form(1e6, tier), SpecularPower::Stable) << name(tier);
  }
  EXPECT_EQ(form(2, Precision::Fp16), SpecularPower::Stable);
  EXPECT_EQ(form(0x1p-7, Precision::Fp16), SpecularPower::Pow);  // alpha u = 2^-18.
}

// fp16 computes its specular factor in fp32 wherever it has a power (mixed
// precision by operation), unless asked not to; no other tier does.
TEST(Analyse, Fp16ComputesItsSpecularFactorInFp32) {
  auto mixed = [](double alpha, Precision precision, AnalysisOptions::Mixed mixed) {
    Scene s = test::one_directional_light();
    s.material.shininess = alpha;
    auto plan = analyse(s, {.precision = precision, .mixed = mixed});
    EXPECT_TRUE(plan.ok()) << format(plan.errors());
    return plan->specular_in_binary32;
  };
  using M = AnalysisOptions::Mixed;
  EXPECT_TRUE(mixed(32, Precision::Fp16, M::Automatic));
  EXPECT_TRUE(mixed(1e4, Precision::Fp16, M::Automatic));
  EXPECT_FALSE(mixed(0, Precision::Fp16, M::Automatic));
  EXPECT_FALSE(mixed(1e4, Precision::Fp16, M::None));
  EXPECT_FALSE(mixed(1e4, Precision::Fp32, M::Automatic));
  EXPECT_FALSE(mixed(1e4, Precision::Fp64, M::Automatic));
}

TEST(Analyse, BakedLightsLoopOverConstantArraysOnlyWhenAsked) {
  // Point light 1 has no specular term: its kind splits into a group of
  // four with both terms and a group of one, which no loop is worth.
  const Scene s = test::many_lights(3, 5, {1});
  const Plan unrolled = plan_of(s);
  EXPECT_TRUE(unrolled.directional_loops.empty());
  EXPECT_TRUE(unrolled.point_loops.empty());
  EXPECT_TRUE(decided(unrolled, "directional lights", "unrolled"));
  EXPECT_TRUE(decided(unrolled, "point lights", "unrolled"));

  auto looped = analyse(s, AnalysisOptions{.baked_form = AnalysisOptions::ListForm::Loop});
  ASSERT_TRUE(looped.ok());
  ASSERT_EQ(looped->directional_loops.size(), 1u);
  EXPECT_EQ(looped->directional_loops[0].lights, (std::vector<std::size_t>{0, 1, 2}));
  ASSERT_EQ(looped->point_loops.size(), 1u);
  EXPECT_EQ(looped->point_loops[0].lights, (std::vector<std::size_t>{0, 2, 3, 4}));
  EXPECT_TRUE(decided(*looped, "point lights 0, 2-4 (diffuse and specular)", "loop over constant arrays"));
  EXPECT_TRUE(decided(*looped, "directional lights 0-2 (diffuse and specular)", "loop over constant arrays"));
  EXPECT_FALSE(decided(*looped, "point lights", "unrolled"));

  // One light of a kind: nothing to loop over, nothing to say.
  const Plan single = plan_of(test::one_directional_light());
  EXPECT_FALSE(decided(single, "directional lights", "unrolled"));
}

}  // namespace
}  // namespace phongc
