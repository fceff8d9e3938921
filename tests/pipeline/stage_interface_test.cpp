// The vertex and fragment shaders of every example (its own in every tier,
// and the uber-shader's) link as one glslang program, and the SPIR-V
// interfaces agree: every fragment input meets a vertex output at its
// location with the same type and interpolation decorations. Hand-broken
// pairs show that both checks can fail.
#include <gtest/gtest.h>

#include <string>

#include "compile/compile.h"
#include "emit/emit.h"
#include "graph/lower.h"
#include "pipeline/pipeline.h"
#include "support/example_plans.h"
#include "support/spirv_interface.h"

namespace phongc {
namespace {

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += "  " + l + "\n";
  return out;
}

TEST(StageInterface, EveryExampleLinksAndTheInterfacesMatch) {
  std::vector<std::string> errors;
  const auto plans = test::example_plans(errors);
  EXPECT_TRUE(errors.empty()) << joined(errors);
  ASSERT_GE(plans.size(), 9u * 3);
  for (const auto& [name, plan] : plans) {
    SCOPED_TRACE(name);
    // One glslang program: a name whose type or location differs between
    // the stages is a link error.
    auto linked = build_graphics_shaders(plan, BuildOptions{});
    ASSERT_TRUE(linked.ok()) << format(linked.errors());
    for (auto level : {OptimisationLevel::None, OptimisationLevel::Performance}) {
      // The modules `phongc build --stage vert|frag` ship, built separately.
      BuildOptions options;
      options.optimisation = level;
      auto vertex = build_shader(plan, ShaderStage::Vertex, options);
      auto fragment = build_shader(plan, ShaderStage::Fragment, options);
      ASSERT_TRUE(vertex.ok()) << format(vertex.errors());
      ASSERT_TRUE(fragment.ok()) << format(fragment.errors());
      if (level == OptimisationLevel::Performance) {
        EXPECT_EQ(vertex->spirv, linked->vertex.spirv) << "linked and separate builds differ";
        EXPECT_EQ(fragment->spirv, linked->fragment.spirv) << "linked and separate builds differ";
      }
      const auto out = test::read_interface(vertex->spirv);
      const auto in = test::read_interface(fragment->spirv);
      ASSERT_TRUE(out.error.empty()) << out.error;
      ASSERT_TRUE(in.error.empty()) << in.error;
      // Unoptimised, the fragment shader declares every varying: exact.
      // Optimised, it may drop inputs it never reads (ambient_only reads none).
      const bool exact = level == OptimisationLevel::None;
      if (exact) {
        EXPECT_GE(out.outputs.size(), 2u);
        EXPECT_EQ(out.outputs.size(), in.inputs.size());
      }
      const auto mismatches = test::interface_mismatches(out, in, exact);
      EXPECT_TRUE(mismatches.empty()) << joined(mismatches);
      EXPECT_EQ(out.builtins.size(), 1u);  // gl_PerVertex (gl_Position).
    }
  }
}

// The studio fragment shader's GLSL, and its vertex shader's with `from`
// replaced by `to`.
struct Pair {
  std::string vertex;
  std::string fragment;
};
Pair studio_pair(const std::string& from, const std::string& to) {
  std::vector<std::string> errors;
  auto scene = load_scene_file(std::filesystem::path(PHONGC_SOURCE_DIR) / "examples" / "studio.json");
  EXPECT_TRUE(scene.ok());
  auto plan = analyse(*scene);
  EXPECT_TRUE(plan.ok());
  const graph::Program program = graph::lower(*plan);
  Pair p{*emit_glsl(*plan, program, ShaderStage::Vertex), *emit_glsl(*plan, program, ShaderStage::Fragment)};
  const auto at = p.vertex.find(from);
  EXPECT_NE(at, std::string::npos) << from << " not in\n" << p.vertex;
  if (at != std::string::npos) p.vertex.replace(at, from.size(), to);
  return p;
}

std::vector<std::string> mismatches_of(const Pair& p) {
  auto vertex = compile_glsl(p.vertex, ShaderStage::Vertex);
  auto fragment = compile_glsl(p.fragment, ShaderStage::Fragment);
  EXPECT_TRUE(vertex.ok()) << (vertex.ok() ? "" : format(vertex.errors())) << p.vertex;
  EXPECT_TRUE(fragment.ok());
  if (!vertex || !fragment) return {"did not compile"};
  return test::interface_mismatches(test::read_interface(*vertex), test::read_interface(*fragment), true);
}

TEST(StageInterface, TheUnchangedPairMatches) {
  const Pair p = studio_pair("v_normal", "v_normal");
  EXPECT_TRUE(mismatches_of(p).empty()) << joined(mismatches_of(p));
  EXPECT_TRUE(compile_linked({{ShaderStage::Vertex, p.vertex}, {ShaderStage::Fragment, p.fragment}}).ok());
}

TEST(StageInterface, LinkFailsOnATypeMismatch) {
  const Pair p = studio_pair("out vec3 v_normal;", "out vec4 v_normal;");
  // The assignment must still compile: widen it.
  Pair q = p;
  const std::string assign = "v_normal = mat3(normal_matrix) * a_normal;";
  q.vertex.replace(q.vertex.find(assign), assign.size(), "v_normal = vec4(mat3(normal_matrix) * a_normal, 0.0);");
  auto linked = compile_linked({{ShaderStage::Vertex, q.vertex}, {ShaderStage::Fragment, q.fragment}});
  ASSERT_FALSE(linked.ok());
  EXPECT_EQ(code(linked.errors().front().id), "P9002");
  EXPECT_NE(linked.errors().front().message.find("v_normal"), std::string::npos) << linked.errors().front().message;
  const auto mismatches = mismatches_of(q);
  ASSERT_EQ(mismatches.size(), 1u) << joined(mismatches);
  EXPECT_NE(mismatches[0].find("vec4<f32>"), std::string::npos) << mismatches[0];
}

TEST(StageInterface, LinkFailsOnALocationMismatch) {
  const Pair p = studio_pair("layout(location = 1) out vec3 v_normal;", "layout(location = 3) out vec3 v_normal;");
  auto linked = compile_linked({{ShaderStage::Vertex, p.vertex}, {ShaderStage::Fragment, p.fragment}});
  ASSERT_FALSE(linked.ok());
  EXPECT_EQ(code(linked.errors().front().id), "P9002");
  const auto mismatches = mismatches_of(p);
  EXPECT_EQ(mismatches.size(), 2u) << joined(mismatches);  // Input 1 unmet, output 3 unread.
}

// What glslang's linker does not see: interpolation qualifiers, and varyings
// matched by location under other names.
TEST(StageInterface, TheSpirvComparisonCatchesWhatTheLinkerDoesNot) {
  {
    const Pair p =
        studio_pair("layout(location = 1) out vec3 v_normal;", "layout(location = 1) flat out vec3 v_normal;");
    EXPECT_TRUE(compile_linked({{ShaderStage::Vertex, p.vertex}, {ShaderStage::Fragment, p.fragment}}).ok());
    const auto mismatches = mismatches_of(p);
    ASSERT_EQ(mismatches.size(), 1u) << joined(mismatches);
    EXPECT_NE(mismatches[0].find("Flat"), std::string::npos) << mismatches[0];
  }
  {
    const Pair p = studio_pair("layout(location = 1) out vec3 v_normal;",
                               "layout(location = 1) noperspective centroid out vec3 v_normal;");
    const auto mismatches = mismatches_of(p);
    ASSERT_EQ(mismatches.size(), 1u) << joined(mismatches);
    EXPECT_NE(mismatches[0].find("NoPerspective Centroid"), std::string::npos) << mismatches[0];
  }
  {
    // Another name at location 1, of another type: the linker matches by name only.
    Pair p =
        studio_pair("layout(location = 1) out vec3 v_normal;", "layout(location = 1) out vec2 n2;\nvec3 v_normal;");
    p.vertex.replace(p.vertex.find("    gl_Position"), 0, "    n2 = v_normal.xy;\n");
    EXPECT_TRUE(compile_linked({{ShaderStage::Vertex, p.vertex}, {ShaderStage::Fragment, p.fragment}}).ok());
    const auto mismatches = mismatches_of(p);
    ASSERT_EQ(mismatches.size(), 1u) << joined(mismatches);
    EXPECT_NE(mismatches[0].find("n2 is vec2<f32>"), std::string::npos) << mismatches[0];
  }
}

}  // namespace
}  // namespace phongc
