// The emitter follows the plan: what a plan leaves out is not in the GLSL,
// and everything emitted compiles and validates.
#include "emit/emit.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "common/shader_interface.h"
#include "compile/compile.h"
#include "emit/print_graph.h"
#include "graph/lower.h"
#include "optimise/optimise.h"
#include "support/scenes.h"

namespace phongc {
namespace {

std::string emit_ok(const Scene& scene, ShaderStage stage, const AnalysisOptions& options = {}) {
  auto plan = analyse(scene, options);
  EXPECT_TRUE(plan.ok()) << (plan.ok() ? "" : format(plan.errors()));
  auto glsl = emit_glsl(*plan, graph::lower(*plan), stage);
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

TEST(Emit, EveryStageCompilesAndValidates) {
  for (auto stage : {ShaderStage::Fragment, ShaderStage::Vertex, ShaderStage::Compute}) {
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

// fp64 normalises fp32 inputs and moderate baked positions: the analysis
// proves every squared length 0 or in range, and the shader takes the plain
// form, normalising a point light's d from the r^2 it attenuates by. fp32
// keeps the scaled form; so does fp64 with a baked position whose square
// leaves double's range.
TEST(Emit, Fp64NormalisesPlainlyWhereTheAnalysisProvesItSafe) {
  AnalysisOptions fp64;
  fp64.precision = Precision::Fp64;
  const std::string proved = emit_ok(rich_scene(), ShaderStage::Compute, fp64);
  EXPECT_NE(proved.find("double r2 = dot(d, d);"), std::string::npos) << proved;
  EXPECT_NE(proved.find("dvec3 S = phongc_direction(d, r2);"), std::string::npos) << proved;
  EXPECT_NE(proved.find("I += lit / max(r2, 1.0LF);"), std::string::npos) << proved;
  EXPECT_EQ(proved.find("max(max(abs("), std::string::npos) << proved;
  expect_valid_spirv(proved, ShaderStage::Compute);

  const std::string fp32 = emit_ok(rich_scene(), ShaderStage::Compute);
  EXPECT_NE(fp32.find("vec3 S = phongc_normalize(d);"), std::string::npos) << fp32;
  EXPECT_NE(fp32.find("max(max(abs("), std::string::npos) << fp32;

  Scene far = rich_scene();
  far.point_lights.front().position = {1e300, 0, 0};
  const std::string unproved = emit_ok(far, ShaderStage::Compute, fp64);
  EXPECT_NE(unproved.find("dvec3 S = phongc_normalize(d);"), std::string::npos) << unproved;
  EXPECT_NE(unproved.find("max(max(abs("), std::string::npos) << unproved;
}

TEST(Emit, SceneTextNeverReachesTheGlsl) {
  Scene s = rich_scene();
  s.name = "*/ #error injected";
  for (auto stage : {ShaderStage::Fragment, ShaderStage::Compute})
    EXPECT_EQ(emit_ok(s, stage).find("injected"), std::string::npos);
}

TEST(Emit, TheVertexShaderPassesUvOnlyWithATexture) {
  namespace si = shader_interface;
  const std::string plain = emit_ok(rich_scene(), ShaderStage::Vertex);
  EXPECT_EQ(plain.find("vec2"), std::string::npos) << plain;
  Scene s = rich_scene();
  s.material.color = TextureColor{7};
  const std::string textured = emit_ok(s, ShaderStage::Vertex);
  const std::string uv_input =
      fmt::format("layout(location = {}) in vec2 {};", si::kUvAttribute.location, si::kUvAttribute.name);
  EXPECT_NE(textured.find(uv_input), std::string::npos) << textured;
  EXPECT_NE(textured.find(fmt::format("{} = {};", si::kUvVarying.name, si::kUvAttribute.name)), std::string::npos)
      << textured;
  EXPECT_EQ(textured.find("sampler"), std::string::npos) << textured;
}

// Both stages declare the varyings of common/shader_interface.h, the vertex
// shader as outputs and the fragment shader as inputs.
TEST(Emit, VertexOutputsAreFragmentInputs) {
  namespace si = shader_interface;
  Scene s = rich_scene();
  s.material.color = TextureColor{7};
  const std::string vertex = emit_ok(s, ShaderStage::Vertex);
  const std::string fragment = emit_ok(s, ShaderStage::Fragment);
  for (const auto& v : {si::kPositionVarying, si::kNormalVarying, si::kUvVarying}) {
    EXPECT_NE(vertex.find(fmt::format("layout(location = {}) out {} {};", v.location, v.glsl_type, v.name)),
              std::string::npos)
        << vertex;
    EXPECT_NE(fragment.find(fmt::format("layout(location = {}) in {} {};", v.location, v.glsl_type, v.name)),
              std::string::npos)
        << fragment;
  }
  EXPECT_NE(vertex.find(fmt::format("layout(std140, set = {}, binding = {}) uniform {} {{\n    mat4 model;\n"
                                    "    mat4 normal_matrix;\n    mat4 view_projection;\n}};",
                                    si::kTransformSet, si::kTransformBinding, si::kTransformBlockName)),
            std::string::npos)
      << vertex;
  EXPECT_NE(vertex.find("gl_Position = view_projection * world;"), std::string::npos) << vertex;
}

// Positions and stage interfaces are fp32 in every tier: the vertex shader is
// the same, and the fragment shader takes vec3 in each.
TEST(Emit, TheVertexShaderIsFp32InEveryTier) {
  const std::string fp32 = emit_ok(rich_scene(), ShaderStage::Vertex);
  for (Precision tier : {Precision::Fp16, Precision::Fp64}) {
    AnalysisOptions options;
    options.precision = tier;
    EXPECT_EQ(emit_ok(rich_scene(), ShaderStage::Vertex, options), fp32);
    const std::string fragment = emit_ok(rich_scene(), ShaderStage::Fragment, options);
    EXPECT_NE(fragment.find("layout(location = 0) in vec3 v_position;"), std::string::npos) << fragment;
    EXPECT_NE(fragment.find("layout(location = 1) in vec3 v_normal;"), std::string::npos) << fragment;
  }
}

// The capture variant is the same shader plus its capture outputs: dropping
// the lines that name a capture gives the plain variant byte for byte, so the
// lighting code the renderer checks is the code users ship.
TEST(Emit, TheCaptureVariantDiffersOnlyByItsCaptureLines) {
  Scene textured = rich_scene();
  textured.material.color = TextureColor{4};
  std::vector<std::pair<std::string, Plan>> plans;
  for (Precision tier : {Precision::Fp16, Precision::Fp32, Precision::Fp64}) {
    AnalysisOptions options;
    options.precision = tier;
    for (const Scene& scene : {rich_scene(), textured}) {
      auto plan = analyse(scene, options);
      ASSERT_TRUE(plan.ok()) << format(plan.errors());
      plans.emplace_back(std::string(name(tier)), *plan);
    }
    plans.emplace_back(std::string("uber ") + std::string(name(tier)), uber_plan(UberLimits{}, tier));
  }
  for (const auto& [label, plan] : plans) {
    const graph::Program program = graph::lower(plan);
    auto plain = emit_glsl(plan, program, ShaderStage::Fragment);
    auto capture = emit_glsl(plan, program, ShaderStage::Fragment, FragmentVariant::Capture);
    ASSERT_TRUE(plain.ok() && capture.ok()) << label;
    std::string kept;
    int captures = 0;
    std::size_t start = 0;
    while (start < capture->size()) {
      const std::size_t end = capture->find('\n', start) + 1;
      const std::string line = capture->substr(start, end - start);
      if (line.find("phongc_capture_") != std::string::npos) ++captures;
      else kept += line;
      start = end;
    }
    EXPECT_EQ(kept, *plain) << label;
    // Declaration and assignment of position and normal, and of uv with a texel.
    EXPECT_EQ(captures, plan.takes_texel() ? 6 : 4) << label << *capture;
    expect_valid_spirv(*capture, ShaderStage::Fragment);
  }
  // Only a fragment shader has the variant.
  const Plan& first = plans.front().second;
  EXPECT_FALSE(emit_glsl(first, graph::lower(first), ShaderStage::Vertex, FragmentVariant::Capture).ok());
}

TEST(Emit, SamePlanGivesSameBytes) {
  EXPECT_EQ(emit_ok(rich_scene(), ShaderStage::Compute), emit_ok(rich_scene(), ShaderStage::Compute));
}

// The lighting functions are the graph printed: the same program prints
// what the shader holds, and an edit to one of its operations prints edited.
TEST(Emit, TheLightingIsPrintedFromTheOperationGraph) {
  auto plan = analyse(rich_scene());
  ASSERT_TRUE(plan.ok());
  graph::Program p = graph::lower(*plan);
  auto glsl = emit_glsl(*plan, p, ShaderStage::Fragment);
  ASSERT_TRUE(glsl.ok());
  EXPECT_NE(glsl->find(print_functions(p, p.utilities, p.functions.size()).substr(1)), std::string::npos);
  EXPECT_NE(glsl->find("vec3 u = vec3(v / m);"), std::string::npos);
  for (auto& e : p.exprs)
    if (e.op == graph::Op::Convert && e.shape == graph::Shape::Vec3 && e.width == graph::Width::Binary32)
      e.width = graph::Width::Binary16;
  EXPECT_NE(print_functions(p, 0, p.utilities).find("f16vec3 u = f16vec3(v / m);"), std::string::npos);
}

}  // namespace
}  // namespace phongc
