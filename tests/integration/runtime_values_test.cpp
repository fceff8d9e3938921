// Shaders with run-time values: one pipeline, many value sets, each matching
// the reference; the generated header and reflection agree with the layout.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "compare/spread.h"
#include "compare/tolerance.h"
#include "load/load.h"
#include "pipeline/pipeline.h"
#include "reference/reference.h"
#include "support/runner.h"
#include "values/held.h"
#include "values/values.h"

// Checked in, and kept current by the golden_generated test.
#include "../../generated/runtime_studio.values.h"
#include "../../generated/uber.values.h"

namespace phongc {
namespace {

namespace fs = std::filesystem;

Scene example(const std::string& name) {
  auto scene = load_scene_file(fs::path(PHONGC_SOURCE_DIR) / "examples" / (name + ".json"));
  EXPECT_TRUE(scene.ok()) << format(scene.errors());
  return *scene;
}

// Value set k of runtime_studio: lights moved and recoloured, material changed.
Scene studio_values(int k) {
  Scene v = example("runtime_studio");
  v.camera = {0.5 * k, 1.0 - k, 5.0 + k};
  v.ambient = {0.02 * k, 0.03, 0.01 * k};
  v.material.ambient.value = {0.1 * k, 0.1 * k, 0.1 * k};
  v.material.diffuse.value = {0.2 + 0.1 * k, 0.9 - 0.2 * k, 0.5};
  v.material.shininess = k == 2 ? 0 : 3.5 * (k + 1);  // Set 2: 0^0 = 1 at run time.
  v.directional_lights[0].direction = {k - 1.0, -1, 0.5 * k};
  v.directional_lights[0].specular = {0.5 * k, 1, 2};
  v.point_lights[0].position = {-1.0 * k, 2, 1};
  v.point_lights[0].diffuse = {3, 1.5 * k, 0.5};
  return v;
}

// Runs `spirv` with each value set and compares with the reference of the
// scene those values make.
void expect_every_value_set_matches(const Scene& structure, const std::vector<std::uint32_t>& spirv, const Plan& plan,
                                    const std::vector<Scene>& value_sets) {
  const auto samples = sample_spread(structure);
  for (std::size_t k = 0; k < value_sets.size(); ++k) {
    auto effective = apply_values(structure, value_sets[k]);
    ASSERT_TRUE(effective.ok()) << format(effective.errors());
    auto bytes = pack_values(plan.block, *effective);
    ASSERT_TRUE(bytes.ok()) << format(bytes.errors());
    auto colors = test::runner().run(spirv, samples, *bytes);
    ASSERT_TRUE(colors.ok()) << format(colors.errors());
    const auto expected = reference::shade_all<double>(rounded_into(*effective, kBinary32), samples);
    const auto c = compare(*colors, expected, fp32_tolerance(*effective));
    EXPECT_TRUE(c.passed()) << "value set " << k << ": " << c.failures << " failures, worst " << c.worst_ratio;
    EXPECT_EQ(c.non_finite, 0u);
  }
}

TEST(RuntimeValues, OnePipelineManyValueSets) {
  const Scene structure = example("runtime_studio");
  auto plan = analyse(structure);
  ASSERT_TRUE(plan.ok());
  auto probe = build_shader(*plan, ShaderStage::Compute, BuildOptions{});
  ASSERT_TRUE(probe.ok()) << format(probe.errors());
  expect_every_value_set_matches(structure, probe->spirv, *plan,
                                 {studio_values(0), studio_values(1), studio_values(2)});
}

TEST(RuntimeValues, RunTimeLightListUnrolledOrInALoop) {
  const Scene structure = example("moving_lanterns");
  std::vector<Scene> sets;
  for (int k = 0; k < 3; ++k) {
    Scene v = structure;
    for (std::size_t i = 0; i < v.point_lights.size(); ++i) {
      v.point_lights[i].position = {std::sin(k + 1.0 * i) * 2, 0.5 + k, std::cos(k + 1.0 * i)};
      v.point_lights[i].diffuse = {0.5 * k, 1, 1.5};
    }
    sets.push_back(v);
  }
  using Form = AnalysisOptions::ListForm;
  for (auto form : {Form::Automatic, Form::Loop, Form::Unrolled}) {
    auto plan = analyse(structure, AnalysisOptions{.list_form = form});
    ASSERT_TRUE(plan.ok());
    ASSERT_TRUE(plan->runtime_point);
    EXPECT_EQ(plan->runtime_point->loop, form == Form::Loop);  // 6 lights: unrolled unless asked.
    auto probe = build_shader(*plan, ShaderStage::Compute, BuildOptions{});
    ASSERT_TRUE(probe.ok());
    expect_every_value_set_matches(structure, probe->spirv, *plan, sets);
  }
}

TEST(RuntimeValues, UberShaderTakesAnySceneUpToItsLimits) {
  const Plan plan = uber_plan(UberLimits{});
  auto probe = build_shader(plan, ShaderStage::Compute, BuildOptions{});
  ASSERT_TRUE(probe.ok()) << format(probe.errors());
  for (const char* name : {"studio", "textured", "sun_diffuse", "matte_constant_specular"}) {
    const Scene scene = example(name);
    auto bytes = pack_values(plan.block, scene);
    ASSERT_TRUE(bytes.ok());
    const auto samples = sample_spread(scene);
    auto colors = test::runner().run(probe->spirv, samples, *bytes);
    ASSERT_TRUE(colors.ok());
    const auto c =
        compare(*colors, reference::shade_all<double>(rounded_into(scene, kBinary32), samples), fp32_tolerance(scene));
    EXPECT_TRUE(c.passed()) << name << ": " << c.failures << " failures";
  }
  Scene crowded = example("studio");
  crowded.point_lights.resize(33);
  EXPECT_TRUE(uber_refuses(crowded, UberLimits{}).has_value());
}

TEST(RuntimeValues, CountOnlyListsNeedValues) {
  auto structure = load_scene(R"({"camera": [0, 0, 5], "material": {"diffuse": 1},
                                   "point_lights": {"count": 2}})",
                              "count.json");
  ASSERT_TRUE(structure.ok()) << format(structure.errors());
  auto plan = analyse(*structure);
  ASSERT_TRUE(plan.ok());
  EXPECT_FALSE(pack_values(plan->block, *structure).ok());
  auto values = load_scene(R"({"camera": [0, 0, 5], "material": {"diffuse": 1},
      "point_lights": [{"position": [0, 0, 2], "diffuse": [1, 1, 1]}, {"position": [1, 0, 1], "diffuse": [2, 0, 0]}]})",
                           "values.json");
  ASSERT_TRUE(values.ok());
  auto probe = build_shader(*plan, ShaderStage::Compute, BuildOptions{});
  ASSERT_TRUE(probe.ok());
  expect_every_value_set_matches(*structure, probe->spirv, *plan, {*values});
}

TEST(RuntimeValues, ValuesThatDoNotFitTheStructureAreRefused) {
  const Scene structure = example("runtime_studio");
  Scene two_lights = structure;
  two_lights.point_lights.push_back(two_lights.point_lights[0]);
  auto e = apply_values(structure, two_lights);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(format(e.errors()).find("built for 1 point_lights, these values have 2"), std::string::npos)
      << format(e.errors());
  Scene scalar_diffuse = structure;
  scalar_diffuse.material.diffuse.rgb = false;
  EXPECT_FALSE(apply_values(structure, scalar_diffuse).ok());
  EXPECT_FALSE(apply_values(example("studio"), structure).ok());  // A baked shader takes no values.
}

// Fills the generated struct field by field, as an application would, and
// checks it holds exactly the bytes phongc's packer writes.
TEST(RuntimeValues, GeneratedHeaderMatchesThePackedBlock) {
  const Scene scene = studio_values(1);
  auto plan = analyse(example("runtime_studio"));
  ASSERT_TRUE(plan.ok());
  auto packed = pack_values(plan->block, scene);
  ASSERT_TRUE(packed.ok());

  phongc_runtime_studio::PhongcValues v{};
  auto put = [](float(&out)[4], const std::array<double, 3>& in) {
    for (int c = 0; c < 3; ++c) out[c] = static_cast<float>(in[c]);
  };
  v.shininess = static_cast<float>(scene.material.shininess);
  Rgb a = scene.ambient;
  for (const auto& l : scene.directional_lights)
    for (int c = 0; c < 3; ++c) a[c] += l.ambient[c];
  for (const auto& l : scene.point_lights)
    for (int c = 0; c < 3; ++c) a[c] += l.ambient[c];
  put(v.ambient, a);
  put(v.camera, scene.camera);
  put(v.material_ambient, scene.material.ambient.value);
  put(v.material_diffuse, scene.material.diffuse.value);
  put(v.material_specular, scene.material.specular.value);
  put(v.directional[0].direction, scene.directional_lights[0].direction);
  put(v.directional[0].diffuse, scene.directional_lights[0].diffuse);
  put(v.directional[0].specular, scene.directional_lights[0].specular);
  put(v.point[0].position, scene.point_lights[0].position);
  put(v.point[0].diffuse, scene.point_lights[0].diffuse);
  put(v.point[0].specular, scene.point_lights[0].specular);

  ASSERT_EQ(sizeof v, packed->size());
  EXPECT_EQ(std::memcmp(&v, packed->data(), sizeof v), 0);
}

void expect_reflection_matches(const std::string& file, const UniformBlock& block) {
  std::ifstream in(fs::path(PHONGC_SOURCE_DIR) / "generated" / file);
  const auto json = nlohmann::json::parse(in)["values_block"];
  EXPECT_EQ(json["set"], 0);
  EXPECT_EQ(json["binding"], 2);
  EXPECT_EQ(json["size"], block.size);
  ASSERT_EQ(json["members"].size(), block.members.size());
  for (std::size_t i = 0; i < block.members.size(); ++i) {
    EXPECT_EQ(json["members"][i]["name"], block.members[i].name);
    EXPECT_EQ(json["members"][i]["offset"], block.members[i].offset);
  }
}

TEST(RuntimeValues, ReflectionAndHeaderAgreeWithTheLayout) {
  auto plan = analyse(example("runtime_studio"));
  ASSERT_TRUE(plan.ok());
  expect_reflection_matches("runtime_studio.frag.json", plan->block);
  EXPECT_EQ(sizeof(phongc_runtime_studio::PhongcValues), plan->block.size);
  const Plan uber = uber_plan(UberLimits{});
  expect_reflection_matches("uber.frag.json", uber.block);
  EXPECT_EQ(sizeof(phongc_uber::PhongcValues), uber.block.size);
  EXPECT_EQ(offsetof(phongc_uber::PhongcValues, point), uber.block.members.back().offset);
}

}  // namespace
}  // namespace phongc
