// The reflection JSON (`phongc build --reflection`) says what the module
// declares, as spirv-cross reads it from the SPIR-V: every descriptor's set,
// binding, type and name; the uniform blocks' members with offsets, sizes
// and strides; the push constants; the vertex inputs and fragment outputs
// with their types; the vertex outputs and fragment inputs; each descriptor's
// count and image dimension; the pipeline layout's sets. Capabilities,
// interpolation and the empty sets, which spirv-cross's reflection does not
// report, are checked against modules made to need them. Skipped only when
// spirv-cross is not installed.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "compile/compile.h"
#include "emit/reflection.h"
#include "pipeline/pipeline.h"
#include "support/example_plans.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

namespace phongc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json reflection_of(const Plan& plan, ShaderStage stage, const std::vector<std::uint32_t>& spirv) {
  auto text = emit_reflection(plan, stage, spirv);
  if (!text) {
    ADD_FAILURE() << format(text.errors());
    return json::object();
  }
  return json::parse(*text);
}

using testing_support::run_and_capture;

std::string spirv_cross() {
  int status = 0;
  std::string path = run_and_capture("command -v spirv-cross 2>/dev/null", status);
  while (!path.empty() && (path.back() == '\n' || path.back() == '\r')) path.pop_back();
  return status == 0 ? path : std::string();
}

// std140 bytes of a member type as spirv-cross names it; a struct's from its
// own members (rounded up to 16).
std::uint32_t std140_size(const json& types, const std::string& type) {
  static const std::map<std::string, std::uint32_t> sizes{{"uint", 4},  {"int", 4},   {"float", 4}, {"vec2", 8},
                                                          {"vec3", 12}, {"vec4", 16}, {"mat4", 64}};
  if (auto it = sizes.find(type); it != sizes.end()) return it->second;
  if (!types.contains(type)) return 0;
  const json& last = types[type]["members"].back();
  const std::uint32_t bytes = last.contains("array")
                                  ? last["array_stride"].get<std::uint32_t>() * last["array"][0].get<std::uint32_t>()
                                  : std140_size(types, last["type"]);
  const std::uint32_t end = last["offset"].get<std::uint32_t>() + bytes;
  return (end + 15) / 16 * 16;
}

// Our block members against spirv-cross's members of the same type.
void expect_members_match(const json& ours, const json& types, const std::string& type_id, const std::string& where) {
  ASSERT_TRUE(types.contains(type_id)) << where;
  const json& theirs = types[type_id]["members"];
  ASSERT_EQ(ours.size(), theirs.size()) << where << ": " << theirs.dump();
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const json& o = ours[i];
    const json& t = theirs[i];
    const std::string at = where + "." + o["name"].get<std::string>();
    EXPECT_EQ(o["name"], t["name"]) << at;
    EXPECT_EQ(o["offset"], t["offset"]) << at;
    const std::string their_type = t["type"];
    if (o.contains("members")) {
      // A struct: spirv-cross names it by id; compare its name and fields.
      EXPECT_EQ(o["type"], types[their_type]["name"]) << at;
      expect_members_match(o["members"], types, their_type, at);
    } else {
      EXPECT_EQ(o["type"], their_type) << at;
    }
    EXPECT_EQ(o["size"].get<std::uint32_t>(), std140_size(types, their_type)) << at;
    if (o.contains("array_count")) {
      ASSERT_TRUE(t.contains("array")) << at;
      EXPECT_EQ(o["array_count"], t["array"][0]) << at;
      EXPECT_EQ(o["array_stride"], t["array_stride"]) << at;
    } else {
      EXPECT_FALSE(t.contains("array")) << at;
    }
    if (o.contains("matrix_stride")) {
      EXPECT_EQ(o["matrix_stride"], t["matrix_stride"]) << at;
      EXPECT_EQ(o["matrix_layout"], "column_major") << at;
      EXPECT_FALSE(t.value("row_major", false)) << at;
    }
  }
}

// The block (values_block or transform_block) at `block`'s set and binding
// among spirv-cross's ubos.
void expect_block_matches(const json& block, const json& cross, const std::string& where) {
  const json ubos = cross.value("ubos", json::array());
  const json* found = nullptr;
  for (const json& u : ubos)
    if (u["set"] == block["set"] && u["binding"] == block["binding"]) found = &u;
  ASSERT_NE(found, nullptr) << where << ": no uniform buffer at " << block["set"] << ", " << block["binding"];
  EXPECT_EQ((*found)["name"], block["block"]) << where;
  EXPECT_EQ((*found)["block_size"], block["size"]) << where;
  expect_members_match(block["members"], cross["types"], (*found)["type"],
                       where + " " + block["block"].get<std::string>());
}

void expect_variables_match(const json& ours, const json& theirs_or_null, const std::string& where) {
  const json theirs =
      theirs_or_null.is_null() ? json::array() : theirs_or_null;  // spirv-cross leaves out an empty list.
  static const std::map<std::string, std::string> formats{
      {"vec2", "R32G32_SFLOAT"}, {"vec3", "R32G32B32_SFLOAT"}, {"vec4", "R32G32B32A32_SFLOAT"}};
  std::map<int, json> by_location;
  for (const json& t : theirs) by_location[t["location"].get<int>()] = t;
  ASSERT_EQ(ours.size(), by_location.size()) << where << ": " << theirs.dump();
  for (const json& o : ours) {
    const std::string at = where + " location " + std::to_string(o["location"].get<int>());
    ASSERT_TRUE(by_location.count(o["location"].get<int>())) << at;
    const json& t = by_location[o["location"].get<int>()];
    EXPECT_EQ(o["name"], t["name"]) << at;
    EXPECT_EQ(o["type"], t["type"]) << at;
    ASSERT_TRUE(formats.count(t["type"])) << at;
    EXPECT_EQ(o["format"], formats.at(t["type"])) << at;
  }
}

// spirv-cross gives an array of descriptors an "array" of sizes, and a
// sampler its GLSL type ("sampler2D", "sampler3D", "samplerCube", ...).
void expect_count_and_image_match(const json& ours, const json& theirs, const std::string& where) {
  const int count = theirs.contains("array") ? theirs["array"][0].get<int>() : 1;
  EXPECT_EQ(ours["count"], count) << where;
  if (ours["type"] != "combined_image_sampler") {
    EXPECT_FALSE(ours.contains("image_dimension")) << where;
    return;
  }
  static const std::map<std::string, std::string> dimensions{
      {"sampler1D", "1D"}, {"sampler2D", "2D"}, {"sampler3D", "3D"}, {"samplerCube", "Cube"}};
  const auto it = dimensions.find(theirs["type"].get<std::string>());
  ASSERT_NE(it, dimensions.end()) << where << ": " << theirs.dump();
  EXPECT_EQ(ours["image_dimension"], it->second) << where;
}

// The stage's descriptors are in the pipeline layout, used by this stage,
// which holds every set from 0 to the highest it uses, an empty one saying
// why it is there.
void expect_layout_holds(const json& ours, ShaderStage stage, const std::string& where) {
  const json& layout = ours["pipeline_layout"];
  const std::string name(stage_name(stage));
  EXPECT_NE(std::find(layout["stages"].begin(), layout["stages"].end(), name), layout["stages"].end()) << where;
  const json& sets = layout["sets"];
  for (std::size_t i = 0; i < sets.size(); ++i) {
    EXPECT_EQ(sets[i]["set"], i) << where;
    EXPECT_EQ(sets[i]["empty"], sets[i]["bindings"].empty()) << where;
    EXPECT_EQ(sets[i].contains("note"), sets[i]["bindings"].empty()) << where << " set " << i;
  }
  if (!sets.empty()) {
    EXPECT_FALSE(sets.back()["empty"]) << where << ": a trailing empty set";
  }
  for (const json& d : ours["descriptors"]) {
    const std::string at = where + " layout set " + d["set"].dump() + " binding " + d["binding"].dump();
    ASSERT_LT(d["set"].get<std::size_t>(), sets.size()) << at;
    const json& bindings = sets[d["set"].get<std::size_t>()]["bindings"];
    const auto it =
        std::find_if(bindings.begin(), bindings.end(), [&](const json& b) { return b["binding"] == d["binding"]; });
    ASSERT_NE(it, bindings.end()) << at;
    for (const char* key : {"type", "name", "count"}) EXPECT_EQ((*it)[key], d[key]) << at << " " << key;
    EXPECT_NE(std::find((*it)["stages"].begin(), (*it)["stages"].end(), name), (*it)["stages"].end()) << at;
  }
}

void expect_reflection_matches(const json& ours, const json& cross, ShaderStage stage, const std::string& where) {
  EXPECT_EQ(ours["stage"], stage_name(stage)) << where;
  ASSERT_EQ(cross["entryPoints"].size(), 1u) << where;
  EXPECT_EQ(ours["entry_point"], cross["entryPoints"][0]["name"]) << where;
  EXPECT_EQ(cross["entryPoints"][0]["mode"], stage_name(stage)) << where;

  // Every resource spirv-cross finds is a descriptor of ours, and no other.
  for (const auto& [key, value] : cross.items())
    EXPECT_TRUE(key == "entryPoints" || key == "types" || key == "inputs" || key == "outputs" || key == "ubos" ||
                key == "ssbos" || key == "textures" || key == "push_constants")
        << where << ": spirv-cross reports " << key << ": " << value.dump();
  std::map<std::pair<int, int>, std::pair<std::string, std::string>> theirs;  // (set, binding) -> (type, name)
  std::map<std::pair<int, int>, json> resources;                              // (set, binding) -> spirv-cross's
  auto collect = [&](const char* key, const char* type) {
    for (const json& r : cross.value(key, json::array())) {
      theirs[{r["set"].get<int>(), r["binding"].get<int>()}] = {type, r["name"].get<std::string>()};
      resources[{r["set"].get<int>(), r["binding"].get<int>()}] = r;
    }
  };
  collect("ubos", "uniform_buffer");
  collect("ssbos", "storage_buffer");
  collect("textures", "combined_image_sampler");
  std::size_t unused = 0;
  for (const json& d : ours["descriptors"]) {
    const std::pair<int, int> key{d["set"].get<int>(), d["binding"].get<int>()};
    const std::string at = where + " set " + std::to_string(key.first) + " binding " + std::to_string(key.second);
    if (!theirs.count(key) && stage == ShaderStage::Compute && d["type"] == "storage_buffer") {
      // The probe ABI's buffers, which the runner always binds: the optimiser
      // drops the samples of a probe that reads none (ambient_only).
      ++unused;
      continue;
    }
    ASSERT_TRUE(theirs.count(key)) << at << " is not in the module";
    EXPECT_EQ(d["type"], theirs[key].first) << at;
    EXPECT_EQ(d["name"], theirs[key].second) << at;
    expect_count_and_image_match(d, resources[key], at);
    if (d["type"] == "uniform_buffer") {
      for (const json& u : cross["ubos"])
        if (u["set"] == key.first && u["binding"] == key.second) {
          EXPECT_EQ(d["size"], u["block_size"]) << at;
        }
    }
  }
  // And no descriptor of the module is missing from ours.
  EXPECT_EQ(ours["descriptors"].size(), theirs.size() + unused) << where << ": " << ours["descriptors"].dump();

  // Uniform blocks, member by member.
  if (ours["values_block"].is_null()) {
    EXPECT_EQ(ours["block"], nullptr) << where;
  } else {
    expect_block_matches(ours["values_block"], cross, where);
    for (const char* key : {"block", "set", "binding", "size", "members"})  // The old format's fields.
      EXPECT_EQ(ours[key], ours["values_block"][key]) << where << " " << key;
  }
  EXPECT_EQ(ours.contains("transform_block"), stage == ShaderStage::Vertex) << where;
  if (stage == ShaderStage::Vertex) expect_block_matches(ours["transform_block"], cross, where);

  // Push constants: the block's name and members; the size covers them.
  const json cross_push = cross.value("push_constants", json::array());
  ASSERT_EQ(ours["push_constants"].size(), cross_push.size()) << where;
  for (std::size_t i = 0; i < cross_push.size(); ++i) {
    const json& o = ours["push_constants"][i];
    const std::string type = cross_push[i]["type"];
    EXPECT_EQ(o["name"], cross["types"][type]["name"]) << where;
    expect_members_match(o["members"], cross["types"], type, where + " push constants");
    const json& last = cross["types"][type]["members"].back();
    EXPECT_EQ(o["size"].get<std::uint32_t>(),
              last["offset"].get<std::uint32_t>() + std140_size(cross["types"], last["type"]))
        << where;
  }

  // The stage interface a renderer describes.
  EXPECT_EQ(ours.contains("vertex_inputs"), stage == ShaderStage::Vertex) << where;
  EXPECT_EQ(ours.contains("fragment_outputs"), stage == ShaderStage::Fragment) << where;
  EXPECT_EQ(ours.contains("vertex_outputs"), stage == ShaderStage::Vertex) << where;
  EXPECT_EQ(ours.contains("fragment_inputs"), stage == ShaderStage::Fragment) << where;
  if (stage == ShaderStage::Vertex) {
    expect_variables_match(ours["vertex_inputs"], cross.value("inputs", json()), where + " inputs");
    expect_variables_match(ours["vertex_outputs"], cross.value("outputs", json()), where + " outputs");
  }
  if (stage == ShaderStage::Fragment) {
    expect_variables_match(ours["fragment_inputs"], cross.value("inputs", json()), where + " inputs");
    expect_variables_match(ours["fragment_outputs"], cross.value("outputs", json()), where + " outputs");
  }
  expect_layout_holds(ours, stage, where);
}

class Reflection : public ::testing::Test {
 protected:
  void SetUp() override {
    tool_ = spirv_cross();
    if (tool_.empty()) GTEST_SKIP() << "spirv-cross is not installed (Debian: apt-get install spirv-cross)";
    temp_.emplace();
    dir_ = temp_->path();
  }
  void TearDown() override { temp_.reset(); }

  json reflect(const std::vector<std::uint32_t>& spirv) {
    const fs::path file = dir_ / "module.spv";
    {
      std::ofstream out(file, std::ios::binary);
      out.write(reinterpret_cast<const char*>(spirv.data()), static_cast<std::streamsize>(spirv.size() * 4));
    }
    int status = 0;
    const std::string text = run_and_capture("'" + tool_ + "' '" + file.string() + "' --reflect", status);
    EXPECT_EQ(status, 0) << text;
    return json::parse(text);
  }

  std::string tool_;
  std::optional<testing_support::TempDir> temp_;
  fs::path dir_;
};

TEST_F(Reflection, AgreesWithSpirvCrossForEveryExampleAndStage) {
  std::vector<std::string> errors;
  const auto plans = test::example_plans(errors);
  ASSERT_GE(plans.size(), 9u * 3);
  std::size_t checked = 0;
  for (const auto& [name, plan] : plans) {
    for (ShaderStage stage : {ShaderStage::Vertex, ShaderStage::Fragment, ShaderStage::Compute}) {
      const std::string where = name + " " + std::string(stage_name(stage));
      auto shader = build_shader(plan, stage, BuildOptions{});
      ASSERT_TRUE(shader.ok()) << where << ": " << format(shader.errors());
      const json ours = reflection_of(plan, stage, shader->spirv);
      expect_reflection_matches(ours, reflect(shader->spirv), stage, where);
      ++checked;
    }
  }
  EXPECT_GE(checked, 9u * 3 * 3);
}

// The check can fail: a reflection that misplaces a member or a binding is caught.
TEST_F(Reflection, AWrongReflectionIsCaught) {
  std::vector<std::string> errors;
  const auto plans = test::example_plans(errors);
  const auto uber =
      std::find_if(plans.begin(), plans.end(), [](const auto& p) { return p.name == "studio uber fp32"; });
  ASSERT_NE(uber, plans.end());
  auto shader = build_shader(uber->plan, ShaderStage::Fragment, BuildOptions{});
  ASSERT_TRUE(shader.ok());
  const json cross = reflect(shader->spirv);
  const json good = reflection_of(uber->plan, ShaderStage::Fragment, shader->spirv);
  for (const char* pointer : {"/values_block/members/2/offset", "/descriptors/0/binding",
                              "/values_block/members/10/members/1/offset", "/fragment_outputs/0/location",
                              "/fragment_inputs/1/location", "/descriptors/1/count", "/pipeline_layout/sets/0/set"}) {
    json bad = good;
    bad[json::json_pointer(pointer)] = bad[json::json_pointer(pointer)].get<int>() + 4;
    ::testing::TestPartResultArray failures;
    {
      ::testing::ScopedFakeTestPartResultReporter reporter(
          ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &failures);
      expect_reflection_matches(bad, cross, ShaderStage::Fragment, "bad");
    }
    EXPECT_GT(failures.size(), 0) << pointer << " changed, yet nothing failed";
  }
}

// What spirv-cross's reflection does not say, against modules made to need it.

const Plan& example_plan(const std::vector<test::NamedPlan>& plans, const std::string& name) {
  const auto it = std::find_if(plans.begin(), plans.end(), [&](const auto& p) { return p.name == name; });
  if (it == plans.end()) throw std::runtime_error("no example plan " + name);
  return it->plan;
}

json built_reflection(const Plan& plan, ShaderStage stage) {
  auto shader = build_shader(plan, stage, BuildOptions{});
  if (!shader) throw std::runtime_error(format(shader.errors()));
  return reflection_of(plan, stage, shader->spirv);
}

const json* capability(const json& reflection, const std::string& name) {
  for (const json& c : reflection["capabilities"])
    if (c["capability"] == name) return &c;
  return nullptr;
}

TEST(ReflectionOfTheModule, EachCapabilityNamesTheFeatureItNeeds) {
  std::vector<std::string> errors;
  const auto plans = test::example_plans(errors);
  const json fp32 = built_reflection(example_plan(plans, "studio fp32"), ShaderStage::Fragment);
  const json fp16 = built_reflection(example_plan(plans, "studio fp16"), ShaderStage::Fragment);
  const json fp64 = built_reflection(example_plan(plans, "studio fp64"), ShaderStage::Fragment);
  ASSERT_NE(capability(fp32, "Shader"), nullptr) << fp32["capabilities"].dump();
  EXPECT_EQ((*capability(fp32, "Shader"))["feature"], nullptr);
  EXPECT_EQ(capability(fp32, "Float16"), nullptr);
  EXPECT_EQ(capability(fp32, "Float64"), nullptr);
  const json* half = capability(fp16, "Float16");
  ASSERT_NE(half, nullptr) << fp16["capabilities"].dump();
  EXPECT_EQ((*half)["feature"], json::parse(R"({"name": "shaderFloat16",
      "struct": "VkPhysicalDeviceShaderFloat16Int8Features", "extension": "VK_KHR_shader_float16_int8",
      "core_version": "1.2", "core_struct": "VkPhysicalDeviceVulkan12Features"})"));
  const json* dbl = capability(fp64, "Float64");
  ASSERT_NE(dbl, nullptr) << fp64["capabilities"].dump();
  EXPECT_EQ((*dbl)["feature"], json::parse(R"({"name": "shaderFloat64", "struct": "VkPhysicalDeviceFeatures",
      "extension": null, "core_version": "1.0", "core_struct": null})"));
  // Every capability of every example's modules is one the table names.
  for (const auto& [name, plan] : plans)
    for (ShaderStage stage : {ShaderStage::Vertex, ShaderStage::Fragment, ShaderStage::Compute}) {
      // Held: a range-for over a member of a temporary reads freed memory.
      const json reflection = built_reflection(plan, stage);
      for (const json& c : reflection["capabilities"])
        EXPECT_FALSE(std::isdigit(static_cast<unsigned char>(c["capability"].get<std::string>()[0])))
            << name << " " << stage_name(stage) << ": " << c.dump();
    }
}

// The interpolation is what the module decorates: a varying made flat says so.
TEST(ReflectionOfTheModule, InterpolationIsTheModules) {
  std::vector<std::string> errors;
  const auto plans = test::example_plans(errors);
  const Plan& plan = example_plan(plans, "studio fp32");
  auto shader = build_shader(plan, ShaderStage::Fragment, BuildOptions{});
  ASSERT_TRUE(shader.ok()) << format(shader.errors());
  const json smooth = reflection_of(plan, ShaderStage::Fragment, shader->spirv);
  for (const json& input : smooth["fragment_inputs"]) EXPECT_EQ(input["interpolation"], "smooth") << input.dump();

  const std::string declaration = "layout(location = 1) in vec3 v_normal;";
  std::string glsl = shader->glsl;
  const auto at = glsl.find(declaration);
  ASSERT_NE(at, std::string::npos) << glsl;
  glsl.replace(at, declaration.size(), "layout(location = 1) flat in vec3 v_normal;");
  auto flat_module = compile_glsl(glsl, ShaderStage::Fragment);
  ASSERT_TRUE(flat_module.ok()) << format(flat_module.errors());
  const json flat = reflection_of(plan, ShaderStage::Fragment, *flat_module);
  EXPECT_EQ(flat["fragment_inputs"][0]["interpolation"], "smooth");
  EXPECT_EQ(flat["fragment_inputs"][1]["interpolation"], "flat");
}

// A baked untextured scene's fragment shader binds nothing, yet its pipeline
// layout needs set 0, empty, because the transform block is at set 1.
TEST(ReflectionOfTheModule, AnEmptySetZeroBeforeTheTransformsIsListed) {
  std::vector<std::string> errors;
  const auto plans = test::example_plans(errors);
  const Plan& plan = example_plan(plans, "studio fp32");
  for (ShaderStage stage : {ShaderStage::Vertex, ShaderStage::Fragment}) {
    const json reflection = built_reflection(plan, stage);
    const json& sets = reflection["pipeline_layout"]["sets"];
    ASSERT_EQ(sets.size(), 2u) << sets.dump();
    EXPECT_EQ(sets[0]["empty"], true);
    EXPECT_EQ(sets[0]["bindings"], json::array());
    EXPECT_NE(sets[0]["note"].get<std::string>().find("set 1 holds PhongcTransform"), std::string::npos)
        << sets[0]["note"];
    EXPECT_EQ(sets[1]["bindings"][0]["name"], "PhongcTransform");
    EXPECT_EQ(sets[1]["bindings"][0]["stages"], json::array({"vert"}));
  }
  EXPECT_EQ(built_reflection(plan, ShaderStage::Fragment)["descriptors"], json::array());
}

// A module that does not read is refused rather than half described.
TEST(ReflectionOfTheModule, AnUnreadableModuleIsRefused) {
  std::vector<std::string> errors;
  const auto plans = test::example_plans(errors);
  const Plan& plan = example_plan(plans, "studio fp32");
  const std::vector<std::uint32_t> garbage{0x07230203, 0x00010000, 0, 10, 0, 0xFFFF0000};
  EXPECT_FALSE(emit_reflection(plan, ShaderStage::Fragment, garbage).ok());
}

}  // namespace
}  // namespace phongc
