// generator/pipeline: the stages chained, without a device. Each plan is
// lowered into its operation graph once, and that one object travels with
// the shaders built from it, so a check walks the graph the shader prints.
#include <gtest/gtest.h>

#include <filesystem>

#include "emit/emit.h"
#include "graph/lower.h"
#include "load/load.h"
#include "pipeline/pipeline.h"

namespace phongc {
namespace {

Plan studio_plan() {
  auto scene = load_scene_file(std::filesystem::path(PHONGC_SOURCE_DIR) / "examples" / "studio.json");
  EXPECT_TRUE(scene.ok());
  auto plan = analyse(*scene);
  EXPECT_TRUE(plan.ok());
  return *plan;
}

TEST(Pipeline, ABuiltShaderCarriesTheGraphItWasPrintedFrom) {
  const Plan plan = studio_plan();
  const SharedProgram program = lowered(plan);
  auto probe = build_shader(plan, program, ShaderStage::Compute, BuildOptions{});
  ASSERT_TRUE(probe.ok()) << format(probe.errors());
  EXPECT_EQ(probe->program.get(), program.get());  // The very object, not a copy or a second lowering.
  EXPECT_EQ(program_of(*probe, plan).get(), program.get());
  // Built without one, the shader lowers the plan itself, and prints the same.
  auto alone = build_shader(plan, ShaderStage::Compute, BuildOptions{});
  ASSERT_TRUE(alone.ok());
  ASSERT_NE(alone->program, nullptr);
  EXPECT_EQ(alone->glsl, probe->glsl);
  EXPECT_EQ(alone->spirv, probe->spirv);
}

TEST(Pipeline, TheGraphicsShadersShareOneGraph) {
  const Plan plan = studio_plan();
  for (FragmentVariant variant : {FragmentVariant::Plain, FragmentVariant::Capture}) {
    auto shaders = build_graphics_shaders(plan, BuildOptions{}, variant);
    ASSERT_TRUE(shaders.ok()) << format(shaders.errors());
    ASSERT_NE(shaders->fragment.program, nullptr);
    EXPECT_EQ(shaders->vertex.program.get(), shaders->fragment.program.get());
  }
  const SharedProgram program = lowered(plan);
  auto given = build_graphics_shaders(plan, program, BuildOptions{}, FragmentVariant::Capture);
  ASSERT_TRUE(given.ok());
  EXPECT_EQ(given->fragment.program.get(), program.get());
}

// A shader built outside build_shader (a benchmark's own pass list) has no
// graph: its check lowers the plan, the same graph by value.
TEST(Pipeline, AShaderWithoutAGraphIsCheckedAgainstThePlans) {
  const Plan plan = studio_plan();
  const BuiltShader bare{ShaderStage::Compute, "", {}, nullptr};
  const SharedProgram program = program_of(bare, plan);
  ASSERT_NE(program, nullptr);
  auto from_it = emit_glsl(plan, *program, ShaderStage::Compute);
  auto fresh = emit_glsl(plan, graph::lower(plan), ShaderStage::Compute);
  ASSERT_TRUE(from_it.ok() && fresh.ok());
  EXPECT_EQ(*from_it, *fresh);
}

}  // namespace
}  // namespace phongc
