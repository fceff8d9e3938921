// Runs hand-written probes that follow common/probe_abi.h on lavapipe and
// checks the colours bit for bit: every input is chosen so the arithmetic is
// exact in fp32 whether or not the driver fuses multiply-adds.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <optional>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "compile/compile.h"
#include "run/run.h"

namespace phongc {
namespace {

// The ABI's declarations, shared by every test probe; `body` computes `vec3 c`
// from `SampleRecord s` and index `i`.
std::string probe(const std::string& body, const std::string& layout = "local_size_x = 64") {
  return "#version 450\n"
         "layout(" +
         layout +
         ") in;\n"
         "struct SampleRecord { vec4 position; vec4 normal; vec4 color; };\n"
         "layout(std430, set = 0, binding = 0) readonly buffer Samples { SampleRecord samples[]; };\n"
         "layout(std430, set = 0, binding = 1) writeonly buffer Colors { vec4 colors[]; };\n"
         "layout(push_constant) uniform Push { uint count; } pc;\n"
         "void main() {\n"
         "  uint i = gl_GlobalInvocationID.x;\n"
         "  if (i >= pc.count) return;\n"
         "  SampleRecord s = samples[i];\n"
         "  vec3 c;\n" +
         body +
         "\n"
         "  colors[i] = vec4(c, 1.0);\n"
         "}\n";
}

std::vector<std::uint32_t> compile(const std::string& glsl) {
  auto spirv = compile_glsl(glsl, ShaderStage::Compute);
  EXPECT_TRUE(spirv.ok()) << (spirv.ok() ? "" : phongc::format(spirv.errors()));
  return spirv.ok() ? *spirv : std::vector<std::uint32_t>{};
}

const std::string kLinearBody = "  c = s.position.xyz + 2.0 * s.normal.xyz + 3.0 * s.color.xyz;";

std::array<float, 3> linear(const Sample& s) {
  std::array<float, 3> c{};
  for (int k = 0; k < 3; ++k) {
    const double exact = double{s.position[k]} + 2.0 * s.normal[k] + 3.0 * s.color[k];
    c[k] = static_cast<float>(exact);
    EXPECT_EQ(double{c[k]}, exact) << "test input is not exact in fp32";
  }
  return c;
}

std::string errors_of(const auto& result) { return result.ok() ? std::string("(no error)") : phongc::format(result.errors()); }

class RunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto opened = ProbeRunner::open("llvmpipe");
    ASSERT_TRUE(opened.ok()) << phongc::format(opened.errors());
    runner_ = std::move(*opened).release();
    linear_ = new std::vector<std::uint32_t>(compile(probe(kLinearBody)));
  }
  static void TearDownTestSuite() {
    delete runner_;
    runner_ = nullptr;
    delete linear_;
    linear_ = nullptr;
  }
  void SetUp() override {
    ASSERT_NE(runner_, nullptr);
    ASSERT_FALSE(linear_->empty());
  }

  static ProbeRunner* runner_;
  static std::vector<std::uint32_t>* linear_;
};
ProbeRunner* RunTest::runner_ = nullptr;
std::vector<std::uint32_t>* RunTest::linear_ = nullptr;

TEST_F(RunTest, OpensLavapipe) { EXPECT_NE(runner_->device_name().find("llvmpipe"), std::string::npos); }

TEST_F(RunTest, ComputesExactColoursInOrder) {
  const std::vector<Sample> samples{
      {{1, 2, 3}, {0, 0, 1}, {1, 1, 1}},
      {{-1.5f, -2.25f, -1000}, {-0.5f, 0.125f, -4}, {0.25f, -0.75f, 2}},
      {{1048576, -4194304, 8388608}, {65536, -131072, 1}, {-1024, 512, -2}},
      {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}},
      {{-0.0f, 7, -7}, {3.5f, -3.5f, 0.0625f}, {0.5f, 100, -100}},
  };
  auto colors = runner_->run(*linear_, samples);
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
  ASSERT_EQ(colors->size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) EXPECT_EQ((*colors)[i], linear(samples[i])) << "sample " << i;
}

TEST_F(RunTest, ZeroSamplesGiveNoColours) {
  auto colors = runner_->run(*linear_, {});
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
  EXPECT_TRUE(colors->empty());
}

TEST_F(RunTest, HundredThousandSamplesEveryValueChecked) {
  constexpr std::uint32_t kCount = 100000;  // Not a multiple of 64.
  std::vector<Sample> samples(kCount);
  for (std::uint32_t i = 0; i < kCount; ++i) {
    const auto f = static_cast<float>(i);
    samples[i] = {{f, -f, f * 0.5f}, {0.25f, f * 0.125f, -2}, {static_cast<float>(i % 7), 1, -f}};
  }
  auto colors = runner_->run(*linear_, samples);
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
  ASSERT_EQ(colors->size(), kCount);
  std::uint32_t wrong = 0;
  for (std::uint32_t i = 0; i < kCount; ++i) {
    if ((*colors)[i] != linear(samples[i]) && ++wrong <= 5) ADD_FAILURE() << "sample " << i << " differs";
  }
  EXPECT_EQ(wrong, 0u);
}

TEST_F(RunTest, UploadsIndexOrderAndZeroW) {
  // The index and the three w components (which the runner sets to 0) come back.
  const auto spirv = compile(probe("  c = vec3(float(i), s.position.w + s.normal.w, s.color.w - 1.0);"));
  std::vector<Sample> samples(200, Sample{{5, 5, 5}, {6, 6, 6}, {7, 7, 7}});
  auto colors = runner_->run(spirv, samples);
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
  ASSERT_EQ(colors->size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    EXPECT_EQ((*colors)[i], (std::array<float, 3>{static_cast<float>(i), 0, -1})) << "sample " << i;
  }
}

TEST_F(RunTest, SeveralShadersOnOneRunner) {
  const std::vector<Sample> samples{{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}, {{-1, -2, -3}, {0.5f, 0.25f, 0}, {2, 0, 1}}};
  const std::vector<std::pair<std::string, std::array<std::array<float, 3>, 2>>> cases{
      {"  c = s.position.xyz;", {{{1, 2, 3}, {-1, -2, -3}}}},
      {"  c = s.normal.zyx;", {{{6, 5, 4}, {0, 0.25f, 0.5f}}}},
      {"  c = s.color.xyz * 2.0 - s.position.xyz;", {{{13, 14, 15}, {5, 2, 5}}}},
      {"  c = vec3(dot(s.position.xyz, s.color.xyz));", {{{50, 50, 50}, {-5, -5, -5}}}},
  };
  for (int round = 0; round < 3; ++round) {
    for (const auto& [body, expected] : cases) {
      auto colors = runner_->run(compile(probe(body)), samples);
      ASSERT_TRUE(colors.ok()) << body << ": " << phongc::format(colors.errors());
      ASSERT_EQ(colors->size(), 2u);
      EXPECT_EQ((*colors)[0], expected[0]) << body;
      EXPECT_EQ((*colors)[1], expected[1]) << body;
    }
  }
  // A smaller run after a larger one returns only its own samples.
  auto colors = runner_->run(*linear_, {samples[1]});
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
  ASSERT_EQ(colors->size(), 1u);
  EXPECT_EQ((*colors)[0], linear(samples[1]));
}

TEST_F(RunTest, RunsSpirvForEveryTargetEnv) {
  // SPIR-V 1.0 (vulkan1.0) through 1.6 (vulkan1.3): lavapipe offers Vulkan 1.3.
  const std::vector<Sample> samples{{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}};
  for (const TargetEnv env : {TargetEnv::Vulkan1_0, TargetEnv::Vulkan1_1, TargetEnv::Vulkan1_2, TargetEnv::Vulkan1_3}) {
    auto spirv = compile_glsl(probe(kLinearBody), ShaderStage::Compute, env);
    ASSERT_TRUE(spirv.ok()) << phongc::format(spirv.errors());
    auto colors = runner_->run(*spirv, samples);
    ASSERT_TRUE(colors.ok()) << name(env) << ": " << phongc::format(colors.errors());
    EXPECT_EQ((*colors)[0], linear(samples[0])) << name(env);
  }
}

TEST_F(RunTest, DoublePrecisionProbe) {
  // Float64 is enabled on the device when it has it (lavapipe does).
  const auto spirv = compile(probe("  dvec3 d = dvec3(s.position.xyz) * 0.5lf + 1.0lf; c = vec3((d - 1.0lf) * 2.0lf);"));
  const std::vector<Sample> samples{{{1, -2, 1024}, {0, 0, 1}, {1, 1, 1}}};
  auto colors = runner_->run(spirv, samples);
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
  EXPECT_EQ((*colors)[0], (std::array<float, 3>{1, -2, 1024}));
}

TEST_F(RunTest, InvalidSpirvIsAnErrorAndTheRunnerStaysUsable) {
  const std::vector<Sample> samples(3);
  const std::vector<std::vector<std::uint32_t>> bad{
      {},
      {0x07230203, 0},
      {0xdeadbeef, 0x00010000, 0, 1, 0, 0x00020011},
      {0x07230203, 0x00010300, 0, 100, 0, 0xffff0011},  // Word count past the end.
  };
  for (const auto& spirv : bad) {
    auto colors = runner_->run(spirv, samples);
    ASSERT_FALSE(colors.ok());
    EXPECT_NE(errors_of(colors).find("invalid probe SPIR-V"), std::string::npos) << errors_of(colors);
  }
  // Truncated real module: structurally broken or invalid either way.
  auto truncated = *linear_;
  truncated.resize(truncated.size() / 2);
  EXPECT_FALSE(runner_->run(truncated, samples).ok());

  auto colors = runner_->run(*linear_, samples);
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
  EXPECT_EQ(colors->size(), 3u);
}

TEST_F(RunTest, RejectsShadersOutsideTheAbi) {
  const std::vector<Sample> samples(10);
  for (const std::string layout : {"local_size_x = 32", "local_size_x = 64, local_size_y = 2",
                                   "local_size_x = 32, local_size_x_id = 0"}) {
    auto wrong_size = runner_->run(compile(probe(kLinearBody, layout)), samples);
    ASSERT_FALSE(wrong_size.ok()) << layout;
    EXPECT_NE(errors_of(wrong_size).find("64x1x1"), std::string::npos) << errors_of(wrong_size);
  }
  // A specialisation constant whose default is 64 is fine: the runner specialises nothing.
  auto spec_size = runner_->run(compile(probe(kLinearBody, "local_size_x = 64, local_size_x_id = 3")), samples);
  EXPECT_TRUE(spec_size.ok()) << errors_of(spec_size);

  auto fragment = compile_glsl("#version 450\nlayout(location = 0) out vec4 o;\nvoid main() { o = vec4(1); }\n",
                               ShaderStage::Fragment);
  ASSERT_TRUE(fragment.ok()) << phongc::format(fragment.errors());
  auto not_compute = runner_->run(*fragment, samples);
  ASSERT_FALSE(not_compute.ok());
  EXPECT_NE(errors_of(not_compute).find("GLCompute"), std::string::npos) << errors_of(not_compute);
}

TEST_F(RunTest, ProbeThatSkipsSamplesIsReported) {
  // Writes only even samples: the odd ones must not come back as stale colours.
  const std::string glsl =
      "#version 450\n"
      "layout(local_size_x = 64) in;\n"
      "layout(std430, set = 0, binding = 1) writeonly buffer Colors { vec4 colors[]; };\n"
      "layout(push_constant) uniform Push { uint count; } pc;\n"
      "void main() {\n"
      "  uint i = gl_GlobalInvocationID.x;\n"
      "  if (i >= pc.count || i % 2u == 1u) return;\n"
      "  colors[i] = vec4(1.0);\n"
      "}\n";
  auto colors = runner_->run(compile(glsl), std::vector<Sample>(100));
  ASSERT_FALSE(colors.ok());
  EXPECT_NE(errors_of(colors).find("50 of 100"), std::string::npos) << errors_of(colors);
  EXPECT_NE(errors_of(colors).find("sample 1"), std::string::npos) << errors_of(colors);
}

TEST(RunOpenTest, FilterMatchingNothingListsDevices) {
  auto opened = ProbeRunner::open("no-such-device-xyz");
  ASSERT_FALSE(opened.ok());
  const std::string message = phongc::format(opened.errors());
  EXPECT_NE(message.find("no-such-device-xyz"), std::string::npos) << message;
  EXPECT_NE(message.find("llvmpipe"), std::string::npos) << message;
}

TEST(RunOpenTest, NoDriverGivesAClearError) {
  // Point the loader at a driver manifest that does not exist (it rescans on
  // every instance), then restore the environment.
  const char* saved = std::getenv("VK_DRIVER_FILES");
  const std::optional<std::string> previous = saved ? std::optional<std::string>(saved) : std::nullopt;
  ::setenv("VK_DRIVER_FILES", "/nonexistent/phongc_no_driver.json", 1);
  auto opened = ProbeRunner::open();
  if (previous) {
    ::setenv("VK_DRIVER_FILES", previous->c_str(), 1);
  } else {
    ::unsetenv("VK_DRIVER_FILES");
  }
  ASSERT_FALSE(opened.ok());
  EXPECT_NE(phongc::format(opened.errors()).find("no Vulkan device found; install mesa-vulkan-drivers for lavapipe"),
            std::string::npos)
      << phongc::format(opened.errors());
  EXPECT_TRUE(ProbeRunner::open("llvmpipe").ok());
}

TEST(RunOpenTest, EmptyFilterOpensTheFirstDevice) {
  auto opened = ProbeRunner::open();
  ASSERT_TRUE(opened.ok()) << phongc::format(opened.errors());
  EXPECT_FALSE((*opened)->device_name().empty());
}

TEST(RunOpenTest, RunnersCanBeOpenedAndClosedRepeatedly) {
  const auto spirv = compile(probe(kLinearBody));
  const std::vector<Sample> samples{{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}};
  for (int i = 0; i < 3; ++i) {
    auto opened = ProbeRunner::open("llvmpipe");
    ASSERT_TRUE(opened.ok()) << phongc::format(opened.errors());
    auto colors = (*opened)->run(spirv, samples);
    ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
    EXPECT_EQ((*colors)[0], (std::array<float, 3>{30, 36, 42}));
  }
}

}  // namespace
}  // namespace phongc
