// Each analysis rule, proven on the SPIR-V itself (disassembled with
// SPIRV-Tools) and on lavapipe against the reference: what a rule drops is
// not in the module, and the shader still matches the model.
#include <gtest/gtest.h>

#include "compare/spread.h"
#include "pipeline/pipeline.h"
#include "support/runner.h"
#include "support/scenes.h"

namespace phongc {
namespace {

using test::rgb;
using test::scalar;

struct Built {
  Plan plan;
  std::string glsl;
  std::vector<std::uint32_t> spirv;
  std::string disassembly;
};

Built build(const Scene& scene) {
  auto plan = analyse(scene);
  EXPECT_TRUE(plan.ok()) << format(plan.errors());
  auto shader = build_shader(*plan, ShaderStage::Fragment, BuildOptions{});
  EXPECT_TRUE(shader.ok()) << format(shader.errors());
  auto text = disassemble(shader->spirv);
  EXPECT_TRUE(text.ok());
  return {*plan, shader->glsl, shader->spirv, *text};
}

// The probe agrees with the reference over the spread (tolerance as in `check`).
void expect_matches_reference(const Scene& scene) {
  auto plan = analyse(scene);
  ASSERT_TRUE(plan.ok());
  auto v = verify(scene, *plan, sample_spread(scene), test::runner(), BuildOptions{});
  ASSERT_TRUE(v.ok()) << format(v.errors());
  EXPECT_TRUE(v->comparison.passed()) << v->comparison.failures << " failures, worst " << v->comparison.worst_ratio;
  EXPECT_EQ(v->comparison.non_finite, 0u);
}

bool has(const std::string& disassembly, const std::string& text) {
  return disassembly.find(text) != std::string::npos;
}

// GLSL.std.450's power instructions, as the disassembler names them.
bool has_power(const std::string& d) { return has(d, " Pow ") || has(d, " Exp2 ") || has(d, " Log2 "); }

Scene with_point_light() {
  Scene s = test::one_directional_light();
  s.point_lights.push_back({{1, 2, 3}, {0.01, 0.02, 0.03}, {1, 0.5, 0.25}, {1, 1, 1}});
  return s;
}

TEST(Specialisation, FractionalShininessUsesPow) {  // The positive control for the tests below.
  Scene s = with_point_light();
  s.material.shininess = 12.5;
  EXPECT_TRUE(has_power(build(s).disassembly));
  expect_matches_reference(s);
}

TEST(Specialisation, ZeroSpecularRemovesEveryPowAndTheViewVector) {
  Scene s = with_point_light();
  s.material.shininess = 12.5;
  s.material.specular = scalar(0);
  const Built b = build(s);
  EXPECT_FALSE(has_power(b.disassembly)) << b.disassembly;
  EXPECT_FALSE(b.plan.needs_view());
  expect_matches_reference(s);
}

TEST(Specialisation, ShininessZeroIsAConstantFactorNotPowOfZero) {
  // lavapipe's pow(0, 0) is 0; the model's 0^0 is 1. The spread has R.V <= 0
  // samples, so a pow would fail the comparison there.
  Scene s = with_point_light();
  s.material.shininess = 0;
  EXPECT_FALSE(has_power(build(s).disassembly));
  expect_matches_reference(s);
}

TEST(Specialisation, ShininessOneIsLinear) {
  Scene s = with_point_light();
  s.material.shininess = 1;
  const Built b = build(s);
  EXPECT_EQ(b.plan.specular_power, SpecularPower::Linear);
  EXPECT_FALSE(has_power(b.disassembly));
  expect_matches_reference(s);
}

TEST(Specialisation, IntegerShininessIsAMultiplicationChain) {
  for (double alpha : {2.0, 5.0, 32.0, 100.0}) {
    Scene s = with_point_light();
    s.material.shininess = alpha;
    const Built b = build(s);
    EXPECT_EQ(b.plan.specular_power, SpecularPower::Chain) << alpha;
    EXPECT_FALSE(has_power(b.disassembly)) << alpha;
    expect_matches_reference(s);
  }
}

TEST(Specialisation, NoPointLightsNoDistanceCode) {
  const Built with = build(with_point_light());
  const Built without = build(test::one_directional_light());
  EXPECT_TRUE(has(with.glsl, "dot(d, d)"));
  EXPECT_FALSE(has(without.glsl, "dot(d, d)"));
  EXPECT_LT(without.spirv.size(), with.spirv.size());
}

TEST(Specialisation, LightsThatContributeNothingCostNothing) {
  // A point light with only an ambient intensity: its ambient is folded in, and
  // the module is byte for byte the one for the scene with that ambient and no light.
  Scene dark = test::one_directional_light();
  dark.point_lights.push_back({{1, 2, 3}, {0.05, 0.05, 0.05}, {0, 0, 0}, {0, 0, 0}});
  Scene none = test::one_directional_light();
  none.ambient = {0.15, 0.15, 0.15};
  EXPECT_EQ(build(dark).spirv, build(none).spirv);
  expect_matches_reference(dark);
}

TEST(Specialisation, SamplerOnlyWithATexture) {
  Scene s = with_point_light();
  EXPECT_FALSE(has(build(s).disassembly, "OpTypeSampledImage"));
  s.material.color = TextureColor{4};
  const Built b = build(s);
  EXPECT_TRUE(has(b.disassembly, "OpTypeSampledImage"));
  EXPECT_TRUE(has(b.disassembly, "OpDecorate %u_color Binding 4"));
  expect_matches_reference(s);
}

TEST(Specialisation, GreyConstantsUseScalarArithmetic) {
  Scene grey = test::one_directional_light();  // Scalar material, white lights, white colour.
  const Built b = build(grey);
  EXPECT_TRUE(b.plan.scalar);
  EXPECT_TRUE(has(b.glsl, "float phongc_illumination("));
  expect_matches_reference(grey);
  Scene tinted = grey;
  tinted.material.color = Rgb{1, 0.5, 0.25};
  EXPECT_FALSE(build(tinted).plan.scalar);
}

TEST(Specialisation, RulesThatMeetStayExact) {
  // Shininess 0 and a texture and an RGB-free ambient-only light together.
  Scene s = with_point_light();
  s.material.shininess = 0;
  s.material.color = TextureColor{1};
  s.directional_lights.push_back({{0, -1, 0}, {0.2, 0.2, 0.2}, {0, 0, 0}, {0, 0, 0}});
  expect_matches_reference(s);
  // RGB material with zero specular in one channel only: the term stays.
  Scene r = with_point_light();
  r.material.specular = rgb(0.5, 0, 0.5);
  r.material.shininess = 7;
  EXPECT_TRUE(build(r).plan.point[0].specular);
  expect_matches_reference(r);
}

// --lights loop: each kind's lights with the same terms loop over constant
// arrays (point light 1, without specular, stays a block of its own); the
// module holds their code once, and the probe still matches the model on
// lavapipe, as the unrolled one does.
TEST(Specialisation, BakedLightsLoopOverConstantArraysWhenAsked) {
  const Scene s = test::many_lights(6, 5, {1});
  auto looped = analyse(s, AnalysisOptions{.baked_form = AnalysisOptions::ListForm::Loop});
  ASSERT_TRUE(looped.ok());
  auto shader = build_shader(*looped, ShaderStage::Fragment, BuildOptions{});
  ASSERT_TRUE(shader.ok()) << format(shader.errors());
  EXPECT_TRUE(has(shader->glsl, "const vec3 directional0_to_light[6] = vec3[]("));
  EXPECT_TRUE(has(shader->glsl, "const vec3 point0_position[4] = vec3[]("));
  EXPECT_TRUE(has(shader->glsl, "for (uint i = 0u; i < 6u; ++i) {"));
  EXPECT_TRUE(has(shader->glsl, "// point light 1\n"));
  EXPECT_FALSE(has(shader->glsl, "// directional light 0\n"));
  const Built unrolled = build(s);
  EXPECT_FALSE(has(unrolled.glsl, "for ("));
  EXPECT_LT(shader->spirv.size(), unrolled.spirv.size());
  for (const Plan* plan : {static_cast<const Plan*>(&*looped), &unrolled.plan}) {
    auto v = verify(s, *plan, sample_spread(s), test::runner(), BuildOptions{});
    ASSERT_TRUE(v.ok()) << format(v.errors());
    EXPECT_TRUE(v->comparison.passed()) << v->comparison.failures << " failures, worst " << v->comparison.worst_ratio;
    EXPECT_EQ(v->comparison.non_finite, 0u);
  }
  // The arrays in each tier's widths (f16vec3 directions, dvec3 everything
  // in fp64), and as floats where every term is grey.
  Scene grey = s;
  grey.material.specular = scalar(0.25);
  for (auto& l : grey.directional_lights) l.diffuse = l.specular = {0.2, 0.2, 0.2};
  for (auto& l : grey.point_lights) {
    l.diffuse = {0.3, 0.3, 0.3};
    if (l.specular != Rgb{0, 0, 0}) l.specular = {0.1, 0.1, 0.1};
  }
  for (const Scene* scene : {&s, static_cast<const Scene*>(&grey)}) {
    for (Precision tier : kPrecisions) {
      auto plan = analyse(*scene, AnalysisOptions{.precision = tier, .baked_form = AnalysisOptions::ListForm::Loop});
      ASSERT_TRUE(plan.ok());
      ASSERT_FALSE(plan->directional_loops.empty());
      EXPECT_EQ(plan->scalar, scene == &grey);
      auto v = verify(*scene, *plan, sample_spread(*scene), test::runner(), BuildOptions{});
      ASSERT_TRUE(v.ok()) << name(tier) << ": " << format(v.errors());
      EXPECT_TRUE(v->comparison.passed()) << name(tier) << ": worst " << v->comparison.worst_ratio;
      EXPECT_EQ(v->bound.outside_bound, 0u) << name(tier);
    }
  }
}

}  // namespace
}  // namespace phongc
