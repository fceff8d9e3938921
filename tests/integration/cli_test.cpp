// The phongc executable as a build step and a CI job would use it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/cli_fixture.h"

namespace {

using namespace phongc::testing_support;
namespace fs = std::filesystem;

TEST_F(Cli, BuildWritesValidatedSpirvGlslAndDepfile) {
  const fs::path spv = dir_ / "studio.spv";
  auto o =
      phongc("build " + example("studio") + " -o " + spv.string() + " --glsl " + (dir_ / "s.frag").string() + " -MD");
  ASSERT_EQ(o.status, 0) << o.err;
  const std::string bytes = read_file(spv);
  ASSERT_GE(bytes.size(), 20u);
  EXPECT_EQ(bytes.substr(0, 4), std::string("\x03\x02\x23\x07", 4));  // SPIR-V magic, little-endian.
  EXPECT_NE(read_file(dir_ / "s.frag").find("void main()"), std::string::npos);
  EXPECT_EQ(read_file(spv.string() + ".d"), spv.string() + ": " + example("studio") + "\n");
}

TEST_F(Cli, BuildIsDeterministic) {
  for (const char* stage : {"frag", "vert", "comp"}) {
    ASSERT_EQ(phongc("build " + example("textured") + " --stage " + stage + " -o " + (dir_ / "a").string()).status, 0);
    ASSERT_EQ(phongc("build " + example("textured") + " --stage " + stage + " -o " + (dir_ / "b").string()).status, 0);
    EXPECT_EQ(read_file(dir_ / "a"), read_file(dir_ / "b"));
  }
}

TEST_F(Cli, BadSceneExitsTwoWithLocatedErrorAndWritesNothing) {
  const fs::path scene = write("bad.json", "{\n  \"camera\": [0, 0, 1],\n  \"material\": {\"diffuse\": -1}\n}\n");
  auto o = phongc("build " + scene.string() + " -o " + (dir_ / "out.spv").string() + " --glsl " +
                  (dir_ / "out.frag").string() + " -MD");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find(scene.string() + ":3:27: error: /material/diffuse: "), std::string::npos) << o.err;
  EXPECT_EQ(files_in_dir(), 1u);  // Only bad.json: no output, no temporary.
}

TEST_F(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(phongc("build").status, 2);
  EXPECT_EQ(phongc("frobnicate").status, 2);
  EXPECT_EQ(phongc("build " + example("studio") + " -o x --stage geom").status, 2);
}

TEST_F(Cli, RunPrintsColoursReferenceAndErrorsAsJson) {
  const fs::path samples = write("samples.json", R"({"samples": [
      {"position": [0, 0, 1], "normal": [0, 0, 1]},
      {"position": [0.5, 0.5, 0], "normal": [0, 0, 2], "color": [0.5, 0.5, 0.5]}]})");
  auto o = phongc("run " + example("studio") + " --samples " + samples.string());
  ASSERT_EQ(o.status, 0) << o.err;
  const auto json = nlohmann::json::parse(o.out);
  EXPECT_EQ(json["precision"], "fp32");
  EXPECT_FALSE(json["device"].get<std::string>().empty());
  ASSERT_EQ(json["colors"].size(), 2u);
  ASSERT_EQ(json["reference"].size(), 2u);
  EXPECT_LT(json["max_rel_error"].get<double>(), 1e-4);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(json["colors"][0][c].get<double>(), json["reference"][0][c].get<double>(), 1e-5);
}

TEST_F(Cli, RunTakesTheCameraFromTheSamples) {
  // The normal halfway between S = (1, 1, 1)/sqrt3 (studio's directional
  // light) and V = +z puts R on V: a full highlight.
  const std::string sample = R"("samples": [{"position": [0, 0, 0], "normal": [0.57735, 0.57735, 1.57735]}])";
  auto here = phongc("run " + example("studio") + " --samples " + write("a.json", "{" + sample + "}").string());
  auto moved = phongc("run " + example("studio") + " --samples " +
                      write("b.json", R"({"camera": [0, 0, 0], )" + sample + "}").string());
  ASSERT_EQ(here.status, 0) << here.err;
  ASSERT_EQ(moved.status, 0) << moved.err;
  // The camera on the surface point: V = 0, so the highlight (m_s l_s = 0.5) is gone.
  EXPECT_GT(nlohmann::json::parse(here.out)["colors"][0][0].get<double>() -
                nlohmann::json::parse(moved.out)["colors"][0][0].get<double>(),
            0.45);
}

TEST_F(Cli, CheckPassesEveryExampleAndSummarises) {
  std::string scenes;
  for (const auto& e : fs::directory_iterator(fs::path(PHONGC_SOURCE_DIR) / "examples"))
    if (e.path().extension() == ".json") scenes += " " + e.path().string();
  auto o = phongc("check" + scenes);
  EXPECT_EQ(o.status, 0) << o.out << o.err;
  EXPECT_NE(o.out.find("device: "), std::string::npos);
  EXPECT_NE(o.out.find(" passed, 0 failed"), std::string::npos) << o.out;
  EXPECT_EQ(o.out.find("FAIL "), std::string::npos) << o.out;
}

TEST_F(Cli, CheckReportsABadSceneAndGoesOn) {
  const fs::path bad = write("bad.json", "{\"camera\": [0, 0, 1]}");
  auto o = phongc("check " + bad.string() + " " + example("studio"));
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.out.find("PASS " + example("studio")), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("1 passed, 1 failed"), std::string::npos) << o.out;
  EXPECT_NE(o.err.find("bad.json:1:1: error: (root): "), std::string::npos) << o.err;
}

TEST_F(Cli, RunFillsTheBlockFromValuesOrRunsTheUberShader) {
  const fs::path samples = write("samples.json", R"({"samples": [{"position": [0, 0, 0], "normal": [0, 0, 1]}]})");
  auto own = phongc("run " + example("runtime_studio") + " --samples " + samples.string());
  ASSERT_EQ(own.status, 0) << own.err;
  // The same structure with brighter lights: the same shader, other values.
  std::ifstream in(example("runtime_studio"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "\"diffuse\": [4, 4, 4]";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "\"diffuse\": [8, 8, 8]");
  auto other = phongc("run " + example("runtime_studio") + " --samples " + samples.string() + " --values " +
                      write("values.json", text).string());
  ASSERT_EQ(other.status, 0) << other.err;
  const auto a = nlohmann::json::parse(own.out), b = nlohmann::json::parse(other.out);
  EXPECT_GT(b["colors"][0][1].get<double>(), a["colors"][0][1].get<double>());
  EXPECT_LT(b["max_rel_error"].get<double>(), 1e-4);
  auto uber = phongc("run " + example("studio") + " --samples " + samples.string() + " --uber");
  ASSERT_EQ(uber.status, 0) << uber.err;
  EXPECT_LT(nlohmann::json::parse(uber.out)["max_rel_error"].get<double>(), 1e-4);
  // Values that do not fit the structure are refused with their location.
  auto bad = phongc("run " + example("runtime_studio") + " --samples " + samples.string() + " --values " +
                    example("sun_diffuse"));
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find(example("sun_diffuse") +
                         ":4:27: error: /material/diffuse: the shader was built for an RGB 'diffuse'"),
            std::string::npos)
      << bad.err;
}

TEST_F(Cli, BakedSceneHasNoValuesBlock) {
  ASSERT_EQ(phongc("build " + example("studio") + " -o " + (dir_ / "s.spv").string() + " --reflection " +
                   (dir_ / "s.json").string())
                .status,
            0);
  const auto j = nlohmann::json::parse(read_file(dir_ / "s.json"));
  EXPECT_EQ(j["block"], nullptr);
  EXPECT_EQ(j["values_block"], nullptr);
  EXPECT_EQ(j["stage"], "frag");
  EXPECT_EQ(j["descriptors"], nlohmann::json::array());
  EXPECT_EQ(j["fragment_outputs"][0]["format"], "R32G32B32A32_SFLOAT");
}

TEST_F(Cli, VertexShaderAndItsReflection) {
  const fs::path spv = dir_ / "t.vert.spv";
  auto o = phongc("build " + example("textured") + " --stage vert -o " + spv.string() + " --glsl " +
                  (dir_ / "t.vert").string() + " --reflection " + (dir_ / "t.vert.json").string());
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(read_file(spv).substr(0, 4), std::string("\x03\x02\x23\x07", 4));
  EXPECT_NE(read_file(dir_ / "t.vert").find("gl_Position = view_projection * world;"), std::string::npos);
  const auto j = nlohmann::json::parse(read_file(dir_ / "t.vert.json"));
  EXPECT_EQ(j["stage"], "vert");
  EXPECT_EQ(j["entry_point"], "main");
  ASSERT_EQ(j["descriptors"].size(), 1u);
  EXPECT_EQ(j["descriptors"][0]["set"], 1);
  EXPECT_EQ(j["descriptors"][0]["binding"], 0);
  EXPECT_EQ(j["descriptors"][0]["type"], "uniform_buffer");
  EXPECT_EQ(j["descriptors"][0]["name"], "PhongcTransform");
  EXPECT_EQ(j["transform_block"]["size"], 192);
  ASSERT_EQ(j["vertex_inputs"].size(), 3u);  // The texture needs uv.
  EXPECT_EQ(j["vertex_inputs"][2]["format"], "R32G32_SFLOAT");
  EXPECT_EQ(j["values_block"], nullptr);
  EXPECT_FALSE(j.contains("fragment_outputs"));
  // The probe's reflection names its buffers and push constants.
  ASSERT_EQ(phongc("build " + example("runtime_studio") + " --stage comp -o " + (dir_ / "p.spv").string() +
                   " --reflection " + (dir_ / "p.json").string())
                .status,
            0);
  const auto p = nlohmann::json::parse(read_file(dir_ / "p.json"));
  EXPECT_EQ(p["descriptors"].size(), 3u);
  EXPECT_EQ(p["push_constants"][0]["size"], 4);
  EXPECT_EQ(p["values_block"]["binding"], 2);
  EXPECT_EQ(p["members"], p["values_block"]["members"]);  // The old format's fields stay.
}

TEST_F(Cli, PrecisionTiersFromTheCommandLine) {
  const fs::path samples = write("samples.json", R"({"samples": [{"position": [0, 0, 0], "normal": [0, 0, 1]}]})");
  for (const char* tier : {"fp16", "fp32", "fp64"}) {
    auto o = phongc("run " + example("lantern_row") + " --samples " + samples.string() + " --precision " + tier);
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_EQ(nlohmann::json::parse(o.out)["precision"], tier);
  }
  auto fp64 = phongc("run " + example("lantern_row") + " --samples " + samples.string() + " --precision fp64");
  EXPECT_LT(nlohmann::json::parse(fp64.out)["max_rel_error"].get<double>(), 1e-13);
  auto explained = phongc("explain --json --precision fp16 " + example("studio"));
  ASSERT_EQ(explained.status, 0) << explained.err;
  const auto j = nlohmann::json::parse(explained.out);
  EXPECT_EQ(j["precision"], "fp16");
  EXPECT_GT(j["error_bound"]["max_lsb8"].get<double>(), 1.0);  // fp16 cannot promise 8-bit accuracy here.
  EXPECT_EQ(phongc("build " + example("studio") + " -o x.spv --precision fp8").status, 2);
}

// fp16's specular factor in fp32 by default, in half with --mixed none: the
// decision, the GLSL and the bound follow.
TEST_F(Cli, MixedNoneKeepsFp16sSpecularFactorInHalf) {
  auto mixed = phongc("explain --precision fp16 " + example("studio"));
  auto half = phongc("explain --precision fp16 --mixed none " + example("studio"));
  ASSERT_EQ(mixed.status, 0) << mixed.err;
  ASSERT_EQ(half.status, 0) << half.err;
  EXPECT_NE(mixed.out.find("specular factor in fp32"), std::string::npos) << mixed.out;
  EXPECT_EQ(half.out.find("specular factor in fp32"), std::string::npos) << half.out;
  auto build = [&](const std::string& flags, const std::string& name) {
    const fs::path glsl = dir_ / (name + ".comp");
    EXPECT_EQ(phongc("build " + example("studio") + " --precision fp16 --stage comp " + flags + " -o " +
                     (dir_ / (name + ".spv")).string() + " --glsl " + glsl.string())
                  .status,
              0);
    return read_file(glsl);
  };
  EXPECT_NE(build("", "mixed").find("float phongc_specular(f16vec3 S"), std::string::npos);
  EXPECT_NE(build("--mixed none", "half").find("float16_t phongc_specular(f16vec3 S"), std::string::npos);
  EXPECT_EQ(phongc("build " + example("studio") + " --mixed sometimes -o " + (dir_ / "x.spv").string()).status, 2);
}

// --lights loop: lantern_row's point lights loop over constant arrays; the
// decision, the GLSL and the refusal of a form that does not exist.
TEST_F(Cli, LightsLoopPutsBakedLightsInConstantArrays) {
  auto unrolled = phongc("explain " + example("lantern_row"));
  auto looped = phongc("explain --lights loop " + example("lantern_row"));
  ASSERT_EQ(unrolled.status, 0) << unrolled.err;
  ASSERT_EQ(looped.status, 0) << looped.err;
  EXPECT_NE(unrolled.out.find("point lights unrolled"), std::string::npos) << unrolled.out;
  EXPECT_NE(looped.out.find("loop over constant arrays"), std::string::npos) << looped.out;
  EXPECT_NE(looped.out.find("point loop 0:"), std::string::npos) << looped.out;
  const fs::path glsl = dir_ / "looped.frag";
  ASSERT_EQ(phongc("build " + example("lantern_row") + " --lights loop -o " + (dir_ / "looped.spv").string() +
                   " --glsl " + glsl.string())
                .status,
            0);
  EXPECT_NE(read_file(glsl).find("const vec3 point0_position["), std::string::npos);
  EXPECT_EQ(phongc("build " + example("lantern_row") + " --lights sometimes -o " + (dir_ / "x.spv").string()).status,
            2);
}

TEST_F(Cli, ExplainListsDecisions) {
  auto o = phongc("explain " + example("sun_diffuse"));
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.out.find("specular dropped: material specular is 0"), std::string::npos) << o.out;
  // sun_diffuse: one directional light, diffuse only: max(SN, 0) * constant, I += it.
  EXPECT_NE(o.out.find("directional light 0: direction 1, diffuse 3"), std::string::npos) << o.out;
  EXPECT_EQ(o.out.find("specular"), o.out.find("specular dropped")) << o.out;  // No specular operations.
  auto j = phongc("explain --json " + example("sun_diffuse"));
  ASSERT_EQ(j.status, 0);
  const auto parsed = nlohmann::json::parse(j.out);
  EXPECT_EQ(parsed["scene"], "sun_diffuse");
  ASSERT_TRUE(parsed["operations"].is_array());
  bool diffuse_counted = false;
  for (const auto& c : parsed["operations"])
    diffuse_counted |= c["light"] == "directional light 0" && c["term"] == "diffuse" && c["operations"] == 3;
  EXPECT_TRUE(diffuse_counted) << j.out;
}

}  // namespace
