// Runs hand-written probes that follow common/probe_abi.h on lavapipe and
// checks the colours bit for bit: every input is chosen so the arithmetic is
// exact in fp32 whether or not the driver fuses multiply-adds.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "compile/compile.h"
#include "run/run.h"

namespace phongc {
namespace {

// The ABI's declarations, shared by every test probe; `body` computes `vec3 c`
// from `SampleRecord s` and index `i`; `declarations` go before main.
std::string probe(const std::string& body, const std::string& layout = "local_size_x = 64",
                  const std::string& declarations = "") {
  return "#version 450\n"
         "layout(" +
         layout +
         ") in;\n"
         "struct SampleRecord { vec4 position; vec4 normal; vec4 color; };\n"
         "layout(std430, set = 0, binding = 0) readonly buffer Samples { SampleRecord samples[]; };\n"
         "layout(std430, set = 0, binding = 1) writeonly buffer Colors { vec4 colors[]; };\n"
         "layout(push_constant) uniform Push { uint count; } pc;\n" +
         declarations +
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

// A std140 block of run-time values at probe_abi::kValuesBinding: two vec4.
const std::string kScaleOffsetBlock =
    "layout(std140, set = 0, binding = 2) uniform Values { vec4 scale; vec4 offset; };\n";
const std::string kScaleOffsetBody = "  c = s.position.xyz * scale.xyz + offset.xyz;";

// The bytes of `floats`, laid out as a std140 block of vec4s (or one float) has them.
std::vector<std::byte> bytes_of(const std::vector<float>& floats) {
  std::vector<std::byte> bytes(floats.size() * sizeof(float));
  std::memcpy(bytes.data(), floats.data(), bytes.size());
  return bytes;
}

// position * scale + offset, exact in fp32 for the inputs the tests use.
std::array<float, 3> scaled(const Sample& s, const std::array<float, 3>& scale, const std::array<float, 3>& offset) {
  std::array<float, 3> c{};
  for (int k = 0; k < 3; ++k) {
    const double exact = double{s.position[k]} * scale[k] + offset[k];
    c[k] = static_cast<float>(exact);
    EXPECT_EQ(double{c[k]}, exact) << "test input is not exact in fp32";
  }
  return c;
}

// `count` samples whose positions are small integers and halves: exact under
// the scales and offsets the tests use.
std::vector<Sample> grid_samples(std::uint32_t count) {
  std::vector<Sample> samples(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    samples[i].position = {static_cast<float>(i % 1000), -static_cast<float>(i % 77) * 0.5f,
                           static_cast<float>(i % 13) - 6.0f};
  }
  return samples;
}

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

TEST_F(RunTest, RunTimeValuesAtBinding2) {
  // One compiled probe, one pipeline layout: two value sets give their own results.
  const auto spirv = compile(probe(kScaleOffsetBody, "local_size_x = 64", kScaleOffsetBlock));
  const std::vector<Sample> samples = grid_samples(1000);
  const std::vector<std::pair<std::array<float, 3>, std::array<float, 3>>> value_sets{
      {{2, -0.5f, 4}, {0.25f, 100, -3}},
      {{-3, 0.125f, 1024}, {-1, 0.5f, 7}},
  };
  for (int round = 0; round < 2; ++round) {
    for (const auto& [scale, offset] : value_sets) {
      const auto values = bytes_of({scale[0], scale[1], scale[2], 0, offset[0], offset[1], offset[2], 0});
      auto colors = runner_->run(spirv, samples, values);
      ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
      ASSERT_EQ(colors->size(), samples.size());
      std::uint32_t wrong = 0;
      for (std::size_t i = 0; i < samples.size(); ++i) {
        if ((*colors)[i] != scaled(samples[i], scale, offset) && ++wrong <= 5) {
          ADD_FAILURE() << "sample " << i << " with scale.x " << scale[0];
        }
      }
      EXPECT_EQ(wrong, 0u);
    }
  }
}

TEST_F(RunTest, ValuesNotAMultipleOf16AreRoundedUp) {
  // A 4-byte block: bound with range 16, as std140 sizes round.
  const auto spirv = compile(
      probe("  c = s.position.xyz * k;", "local_size_x = 64",
            "layout(std140, set = 0, binding = 2) uniform Values { float k; };\n"));
  const std::vector<Sample> samples{{{1, -2, 0.5f}, {}, {}}};
  for (const float k : {3.0f, -0.25f}) {
    auto colors = runner_->run(spirv, samples, bytes_of({k}));
    ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
    EXPECT_EQ((*colors)[0], (std::array<float, 3>{k, -2 * k, 0.5f * k}));
  }
}

TEST_F(RunTest, BakedProbesIgnoreValuesAndValuesProbesSeeZerosWithoutThem) {
  const std::vector<Sample> samples{{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}};
  // A baked probe (no binding 2), with and without values.
  for (const auto& values : {std::vector<std::byte>{}, bytes_of({1, 2, 3, 4, 5, 6, 7, 8})}) {
    auto colors = runner_->run(*linear_, samples, values);
    ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
    EXPECT_EQ((*colors)[0], linear(samples[0]));
  }
  // A probe reading binding 2, given no values, reads the zero-filled buffer,
  // not the values of the run before.
  const auto spirv = compile(probe(kScaleOffsetBody, "local_size_x = 64", kScaleOffsetBlock));
  ASSERT_TRUE(runner_->run(spirv, samples, bytes_of({1, 1, 1, 0, 5, 5, 5, 0})).ok());
  auto colors = runner_->run(spirv, samples);
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
  EXPECT_EQ((*colors)[0], (std::array<float, 3>{0, 0, 0}));
  // Fewer values than the block: the rest reads zero (offset here).
  colors = runner_->run(spirv, samples, bytes_of({2, 2, 2, 0}));
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
  EXPECT_EQ((*colors)[0], (std::array<float, 3>{2, 4, 6}));
}

TEST_F(RunTest, OversizedValuesAreAnError) {
  // lavapipe's maxUniformBufferRange is 65536 bytes: that much fits, one more byte does not.
  const auto spirv = compile(probe(kScaleOffsetBody, "local_size_x = 64", kScaleOffsetBlock));
  const std::vector<Sample> samples{{{1, 2, 3}, {}, {}}};
  std::vector<std::byte> values(65536, std::byte{0});
  const auto ones = bytes_of({1, 1, 1, 0, 0.5f, 0.5f, 0.5f, 0});
  std::copy(ones.begin(), ones.end(), values.begin());
  auto fits = runner_->run(spirv, samples, values);
  ASSERT_TRUE(fits.ok()) << phongc::format(fits.errors());
  EXPECT_EQ((*fits)[0], (std::array<float, 3>{1.5f, 2.5f, 3.5f}));

  for (const std::size_t size : {std::size_t{65537}, std::size_t{1} << 24}) {
    values.resize(size);
    auto colors = runner_->run(spirv, samples, values);
    ASSERT_FALSE(colors.ok()) << size;
    EXPECT_NE(errors_of(colors).find("maxUniformBufferRange is 65536 bytes"), std::string::npos) << errors_of(colors);
    EXPECT_NE(errors_of(colors).find(std::to_string(size) + " bytes of run-time values"), std::string::npos)
        << errors_of(colors);
    auto timed = runner_->time_dispatches(spirv, samples, values, 0, 1);
    ASSERT_FALSE(timed.ok());
    EXPECT_NE(errors_of(timed).find("maxUniformBufferRange"), std::string::npos) << errors_of(timed);
  }
  auto colors = runner_->run(*linear_, samples);
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
  EXPECT_EQ((*colors)[0], linear(samples[0]));
}

TEST_F(RunTest, RejectsDescriptorsOutsideTheAbi) {
  const std::vector<Sample> samples(4);
  const std::vector<std::pair<std::string, std::string>> cases{
      // Binding 2 as a storage buffer instead of the values' uniform buffer.
      {"layout(std430, set = 0, binding = 2) readonly buffer V { vec4 scale; };\n", "is a storage buffer"},
      // The samples as a uniform buffer.
      {"layout(std140, set = 0, binding = 0) uniform V { vec4 scale; };\n", "is a uniform buffer"},
      {"layout(std140, set = 0, binding = 3) uniform V { vec4 scale; };\n", "set 0, binding 3 is not in probe_abi"},
      {"layout(std140, set = 1, binding = 2) uniform V { vec4 scale; };\n", "set 1, binding 2 is not in probe_abi"},
      {"layout(std140, set = 0, binding = 2) uniform V { vec4 scale; } v[2];\n", "array of descriptors"},
      {"layout(set = 0, binding = 2) uniform sampler2D tex;\n", "non-buffer descriptor"},
  };
  for (const auto& [declaration, expected] : cases) {
    // Each case uses its descriptor, so the compiler keeps it.
    std::string use = "  c = s.position.xyz;";
    if (declaration.find("sampler2D") != std::string::npos) {
      use += " c += textureLod(tex, vec2(0), 0.0).rgb;";
    } else if (declaration.find("v[2]") != std::string::npos) {
      use += " c += v[1].scale.xyz;";
    } else {
      use += " c += scale.xyz;";
    }
    // Binding 0 redeclared: leave the ABI's samples out of that probe.
    std::string glsl = probe(use, "local_size_x = 64", declaration);
    if (declaration.find("binding = 0") != std::string::npos) {
      const std::string samples_decl =
          "layout(std430, set = 0, binding = 0) readonly buffer Samples { SampleRecord samples[]; };\n";
      glsl.erase(glsl.find(samples_decl), samples_decl.size());
      const std::string read = "  SampleRecord s = samples[i];\n";
      glsl.replace(glsl.find(read), read.size(), "  SampleRecord s = SampleRecord(vec4(0), vec4(0), vec4(0));\n");
    }
    auto colors = runner_->run(compile(glsl), samples);
    ASSERT_FALSE(colors.ok()) << declaration;
    EXPECT_NE(errors_of(colors).find(expected), std::string::npos) << declaration << errors_of(colors);
    EXPECT_NE(errors_of(colors).find("invalid probe SPIR-V"), std::string::npos) << errors_of(colors);
  }
  // Old-style storage buffers (Uniform + BufferBlock, SPIR-V 1.0) are still storage buffers.
  auto spirv_1_0 = compile_glsl(probe(kScaleOffsetBody, "local_size_x = 64", kScaleOffsetBlock),
                                ShaderStage::Compute, TargetEnv::Vulkan1_0);
  ASSERT_TRUE(spirv_1_0.ok()) << phongc::format(spirv_1_0.errors());
  auto colors = runner_->run(*spirv_1_0, {{{1, 2, 3}, {}, {}}}, bytes_of({2, 2, 2, 0, 1, 1, 1, 0}));
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
  EXPECT_EQ((*colors)[0], (std::array<float, 3>{3, 5, 7}));
}

TEST_F(RunTest, TimesDispatches) {
  constexpr std::uint32_t kCount = 262144;
  const auto spirv = compile(probe(kScaleOffsetBody, "local_size_x = 64", kScaleOffsetBlock));
  const std::vector<Sample> samples = grid_samples(kCount);
  const std::array<float, 3> scale{2, -0.5f, 4}, offset{0.25f, 100, -3};
  const auto values = bytes_of({scale[0], scale[1], scale[2], 0, offset[0], offset[1], offset[2], 0});

  auto timing = runner_->time_dispatches(spirv, samples, values, 1, 3);
  ASSERT_TRUE(timing.ok()) << phongc::format(timing.errors());
  EXPECT_TRUE(timing->clock == "gpu timestamps" || timing->clock == "host wall clock") << timing->clock;
  ASSERT_EQ(timing->seconds.size(), 3u);
  for (const double s : timing->seconds) {
    EXPECT_TRUE(std::isfinite(s)) << s;
    EXPECT_GT(s, 0.0);
    EXPECT_LT(s, 60.0);
  }
  // No warm-up is fine too.
  auto cold = runner_->time_dispatches(*linear_, samples, {}, 0, 1);
  ASSERT_TRUE(cold.ok()) << phongc::format(cold.errors());
  EXPECT_EQ(cold->seconds.size(), 1u);

  // The runner is still right afterwards, for the same probe with other values.
  const std::array<float, 3> scale2{-3, 0.125f, 1024}, offset2{-1, 0.5f, 7};
  const auto values2 = bytes_of({scale2[0], scale2[1], scale2[2], 0, offset2[0], offset2[1], offset2[2], 0});
  auto colors = runner_->run(spirv, samples, values2);
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
  ASSERT_EQ(colors->size(), kCount);
  std::uint32_t wrong = 0;
  for (std::uint32_t i = 0; i < kCount; ++i) {
    if ((*colors)[i] != scaled(samples[i], scale2, offset2) && ++wrong <= 5) ADD_FAILURE() << "sample " << i;
  }
  EXPECT_EQ(wrong, 0u);
}

TEST_F(RunTest, TimingArgumentsAreChecked) {
  const std::vector<Sample> samples(8);
  for (const int repetitions : {0, -1}) {
    auto timing = runner_->time_dispatches(*linear_, samples, {}, 0, repetitions);
    ASSERT_FALSE(timing.ok());
    EXPECT_NE(errors_of(timing).find("at least one timed repetition"), std::string::npos) << errors_of(timing);
  }
  auto negative_warmup = runner_->time_dispatches(*linear_, samples, {}, -1, 1);
  ASSERT_FALSE(negative_warmup.ok());
  EXPECT_NE(errors_of(negative_warmup).find("warmup"), std::string::npos) << errors_of(negative_warmup);
  auto no_samples = runner_->time_dispatches(*linear_, {}, {}, 0, 1);
  ASSERT_FALSE(no_samples.ok());
  EXPECT_NE(errors_of(no_samples).find("at least one sample"), std::string::npos) << errors_of(no_samples);
  auto bad_spirv = runner_->time_dispatches({0x07230203, 0}, samples, {}, 0, 1);
  ASSERT_FALSE(bad_spirv.ok());
  EXPECT_NE(errors_of(bad_spirv).find("invalid probe SPIR-V"), std::string::npos) << errors_of(bad_spirv);
  auto colors = runner_->run(*linear_, samples);
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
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
