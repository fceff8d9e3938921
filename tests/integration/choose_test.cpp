// "precision": "auto": the cheapest tier whose bound meets the tolerance.
#include "pipeline/choose.h"

#include <gtest/gtest.h>

#include "compare/spread.h"
#include "load/load.h"
#include "pipeline/pipeline.h"
#include "support/runner.h"

namespace phongc {
namespace {

Scene with_goal(const char* tolerance) {
  auto scene = load_scene(std::string(R"({"camera": [0, 1, 4], "precision": "auto", "tolerance": )") + tolerance +
                              R"(, "material": {"ambient": 0.2, "diffuse": 0.7, "specular": 0.5, "shininess": 40.5},
                 "directional_lights": [{"direction": [-1, -1, -1], "diffuse": [1, 1, 1], "specular": [1, 1, 1]}]})",
                          "auto.json");
  EXPECT_TRUE(scene.ok()) << format(scene.errors());
  return *scene;
}

TEST(ChoosePrecision, PicksTheCheapestTierWhoseBoundMeetsTheGoal) {
  const Scene display = with_goal(R"({"lsb8": 0.5})");
  auto plan = choose_plan(display, *display.accuracy_goal);
  ASSERT_TRUE(plan.ok()) << format(plan.errors());
  EXPECT_EQ(plan->precision, Precision::Fp32);
  EXPECT_EQ(plan->decisions.front().subject, "precision auto");

  const Scene strict = with_goal(R"({"relative": 1e-9})");
  plan = choose_plan(strict, *strict.accuracy_goal);
  ASSERT_TRUE(plan.ok());
  EXPECT_EQ(plan->precision, Precision::Fp64);
  EXPECT_NE(plan->decisions.front().reason.find("fp32 bounds it by"), std::string::npos);
}

// --lights lays out whichever plan the choice makes: the same tier, its
// lights in a loop.
TEST(ChoosePrecision, TheLightsLayoutLeavesTheChoiceAlone) {
  Scene strict = with_goal(R"({"relative": 1e-9})");
  strict.directional_lights.push_back(strict.directional_lights[0]);
  strict.directional_lights[1].direction = {1, -1, -1};
  auto unrolled = choose_plan(strict, *strict.accuracy_goal);
  auto looped = choose_plan(strict, *strict.accuracy_goal, AnalysisOptions::ListForm::Loop);
  ASSERT_TRUE(unrolled.ok() && looped.ok());
  EXPECT_EQ(looped->precision, unrolled->precision);
  EXPECT_TRUE(unrolled->directional_loops.empty());
  ASSERT_EQ(looped->directional_loops.size(), 1u);
  EXPECT_EQ(looped->directional_loops[0].lights.size(), 2u);
  EXPECT_EQ(looped->decisions.front().subject, "precision auto");
}

TEST(ChoosePrecision, TheChosenShaderMeetsTheGoalOnTheDevice) {
  const Scene strict = with_goal(R"({"relative": 1e-9})");
  auto plan = choose_plan(strict, *strict.accuracy_goal);
  ASSERT_TRUE(plan.ok());
  auto v = verify(strict, *plan, sample_spread(strict), test::runner(), BuildOptions{});
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(v->bound.outside_bound, 0u);
}

// A sharp highlight (shininess 1e4, specular only) at 1e-3 relative: fp32
// with the stable power bounds it by 9.6e-4, where the bound once took the
// vectors' errors into x = R.V whole (7.6e-2) and sent "auto" to fp64.
TEST(ChoosePrecision, ASharpHighlightAtOneThousandthStaysInFp32) {
  auto scene = load_scene(R"({"camera": [0, 0, 5], "precision": "auto", "tolerance": {"relative": 1e-3},
      "material": {"specular": 1, "shininess": 10000},
      "directional_lights": [{"direction": [0, 0, -1], "specular": [1, 1, 1]}]})",
                          "sharp.json");
  ASSERT_TRUE(scene.ok()) << format(scene.errors());
  auto plan = choose_plan(*scene, *scene->accuracy_goal);
  ASSERT_TRUE(plan.ok()) << format(plan.errors());
  EXPECT_EQ(plan->precision, Precision::Fp32);
  EXPECT_EQ(plan->specular_power, SpecularPower::Stable);
  auto v = verify(*scene, *plan, sample_spread(*scene), test::runner(), BuildOptions{});
  ASSERT_TRUE(v.ok()) << format(v.errors());
  EXPECT_EQ(v->bound.outside_bound, 0u);
}

TEST(ChoosePrecision, AnUnreachableGoalIsALocatedError) {
  const Scene impossible = with_goal(R"({"relative": 1e-30})");
  auto plan = choose_plan(impossible, *impossible.accuracy_goal);
  ASSERT_FALSE(plan.ok());
  EXPECT_NE(format(plan.errors()).find("auto.json:1:57: error: /tolerance: no tier meets relative error 1e-30"),
            std::string::npos)
      << format(plan.errors());
}

TEST(ChoosePrecision, ToleranceWithoutAutoIsRefused) {
  auto scene = load_scene(R"({"camera": [0, 0, 1], "material": {}, "tolerance": {"lsb8": 1}})", "t.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_NE(format(scene.errors()).find("'tolerance' is only used with \"precision\": \"auto\""), std::string::npos);
  auto missing = load_scene(R"({"camera": [0, 0, 1], "material": {}, "precision": "auto"})", "t.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(format(missing.errors()).find("needs a \"tolerance\""), std::string::npos);
}

}  // namespace
}  // namespace phongc
