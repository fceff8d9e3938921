// The emitter follows the plan: what a plan leaves out is not in the GLSL,
// and everything emitted compiles and validates.
#include "emit/emit.h"

#include <gtest/gtest.h>

#include "compile/compile.h"
#include "optimise/optimise.h"
#include "support/scenes.h"

namespace phongc {
namespace {

std::string emit_ok(const Scene& scene, ShaderStage stage) {
  auto plan = analyse(scene);
  EXPECT_TRUE(plan.ok()) << (plan.ok() ? "" : format(plan.errors()));
  auto glsl = emit_glsl(*plan, stage);
  EXPECT_TRUE(glsl.ok());
  return glsl.ok() ? *glsl : std::string();
}

void expect_valid_spirv(const std::string& glsl, ShaderStage stage) {
  auto spirv = compile_glsl(glsl, stage);
  ASSERT_TRUE(spirv.ok()) << format(spirv.errors()) << glsl;
  auto optimised = optimise_and_validate(*spirv, OptimisationLevel::Performance);
  EXPECT_TRUE(optimised.ok()) << format(optimised.errors());
}

Scene rich_scene() {
  Scene s = test::one_directional_light();
  s.material.shininess = 12.5;
  s.point_lights.push_back({{1, 2, 3}, {0.01, 0.02, 0.03}, {1, 0.5, 0.25}, {1, 1, 1}});
  return s;
}

TEST(Emit, BothStagesCompileAndValidate) {
  for (auto stage : {ShaderStage::Fragment, ShaderStage::Compute}) {
    expect_valid_spirv(emit_ok(rich_scene(), stage), stage);
    Scene textured = rich_scene();
    textured.material.color = TextureColor{2};
    expect_valid_spirv(emit_ok(textured, stage), stage);
  }
}

TEST(Emit, ConstantsAreBakedAsShortestFloatLiterals) {
  const std::string glsl = emit_ok(rich_scene(), ShaderStage::Fragment);
  // ambient: m_a * (a + l_a) = 0.2 * (0.11, 0.12, 0.13), rounded once to float.
  EXPECT_NE(glsl.find("vec3 I = vec3(0.022, 0.024, 0.026);"), std::string::npos) << glsl;
  EXPECT_NE(glsl.find("const vec3 S = vec3(-0.0, -0.0, 1.0);"), std::string::npos) << glsl;
  EXPECT_NE(glsl.find("return pow(x, 12.5);"), std::string::npos) << glsl;
  EXPECT_NE(glsl.find("vec3(1.0, 2.0, 3.0) - position"), std::string::npos) << glsl;
}

TEST(Emit, ShininessZeroEmitsNoPowAndNoViewVector) {
  Scene s = rich_scene();
  s.material.shininess = 0;
  const std::string glsl = emit_ok(s, ShaderStage::Fragment);
  EXPECT_EQ(glsl.find("pow("), std::string::npos) << glsl;
  EXPECT_EQ(glsl.find("vec3 V"), std::string::npos) << glsl;
  expect_valid_spirv(glsl, ShaderStage::Fragment);
}

TEST(Emit, SamplerOnlyWithATexture) {
  EXPECT_EQ(emit_ok(rich_scene(), ShaderStage::Fragment).find("sampler2D"), std::string::npos);
  Scene s = rich_scene();
  s.material.color = TextureColor{7};
  const std::string glsl = emit_ok(s, ShaderStage::Fragment);
  EXPECT_NE(glsl.find("layout(set = 0, binding = 7) uniform sampler2D u_color;"), std::string::npos) << glsl;
  EXPECT_NE(glsl.find("texture(u_color, v_uv).rgb"), std::string::npos) << glsl;
}

TEST(Emit, NoPointLightCodeWithoutPointLights) {
  const std::string glsl = emit_ok(test::one_directional_light(), ShaderStage::Compute);
  EXPECT_EQ(glsl.find("point light"), std::string::npos) << glsl;
  EXPECT_EQ(glsl.find("dot(d, d)"), std::string::npos) << glsl;
}

TEST(Emit, SceneTextNeverReachesTheGlsl) {
  Scene s = rich_scene();
  s.name = "*/ #error injected";
  for (auto stage : {ShaderStage::Fragment, ShaderStage::Compute})
    EXPECT_EQ(emit_ok(s, stage).find("injected"), std::string::npos);
}

TEST(Emit, SamePlanGivesSameBytes) {
  EXPECT_EQ(emit_ok(rich_scene(), ShaderStage::Compute), emit_ok(rich_scene(), ShaderStage::Compute));
}

}  // namespace
}  // namespace phongc
