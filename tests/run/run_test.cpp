// Runs hand-written probes that follow common/probe_abi.h on the first Vulkan
// device (lavapipe in CI) and checks the colours bit for bit: every input is chosen so the arithmetic is
// exact in fp32 whether or not the driver fuses multiply-adds.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/probe_abi.h"
#include "compile/compile.h"
#include "run/render.h"
#include "run/run.h"
#include "run/spirv_check.h"
#include "spirv/module.h"
#include "support/test_probe.h"

namespace phongc {
namespace {

std::string probe(const std::string& body, const std::string& layout = "local_size_x = 64",
                  const std::string& declarations = "") {
  return testing_support::test_probe(body, layout, declarations);
}

// The same probe writing `dvec4 colors[]` (probe_abi::ColorFormat::Float64):
// `body` computes `dvec3 c`.
std::string probe64(const std::string& body, const std::string& declarations = "") {
  std::string glsl = probe(body, "local_size_x = 64", declarations);
  const auto replace = [&glsl](const std::string& from, const std::string& to) {
    const auto at = glsl.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) glsl.replace(at, from.size(), to);
  };
  replace("{ vec4 colors[]; }", "{ dvec4 colors[]; }");
  replace("  vec3 c;\n", "  dvec3 c;\n");
  replace("colors[i] = vec4(c, 1.0);", "colors[i] = dvec4(c, 1.0lf);");
  return glsl;
}

std::vector<std::uint32_t> compile(const std::string& glsl) {
  auto spirv = compile_glsl(glsl, ShaderStage::Compute);
  EXPECT_TRUE(spirv.ok()) << (spirv.ok() ? "" : phongc::format(spirv.errors()));
  return spirv.ok() ? *spirv : std::vector<std::uint32_t>{};
}

const std::string kLinearBody = "  c = s.position.xyz + 2.0 * s.normal.xyz + 3.0 * s.color.xyz;";

// A colour as ProbeRunner::run returns it.
using Rgb = std::array<double, 3>;

// The double values of fp32 results, as run() widens them.
Rgb widen(const std::array<float, 3>& c) { return {c[0], c[1], c[2]}; }

Rgb linear(const Sample& s) {
  std::array<float, 3> c{};
  for (int k = 0; k < 3; ++k) {
    const double exact = double{s.position[k]} + 2.0 * s.normal[k] + 3.0 * s.color[k];
    c[k] = static_cast<float>(exact);
    EXPECT_EQ(double{c[k]}, exact) << "test input is not exact in fp32";
  }
  return widen(c);
}

std::string errors_of(const auto& result) {
  return result.ok() ? std::string("(no error)") : phongc::format(result.errors());
}

// The tests run on whichever Vulkan device comes first (lavapipe in CI).
// What only lavapipe promises (its limits, the features it lacks, division
// correctly rounded, running what the specification forbids) is checked
// where lavapipe is the device, the reason next to each check.
bool is_lavapipe(const std::string& device_name) { return device_name.find("llvmpipe") != std::string::npos; }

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
Rgb scaled(const Sample& s, const std::array<float, 3>& scale, const std::array<float, 3>& offset) {
  std::array<float, 3> c{};
  for (int k = 0; k < 3; ++k) {
    const double exact = double{s.position[k]} * scale[k] + offset[k];
    c[k] = static_cast<float>(exact);
    EXPECT_EQ(double{c[k]}, exact) << "test input is not exact in fp32";
  }
  return widen(c);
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
    auto opened = ProbeRunner::open();
    ASSERT_TRUE(opened.ok()) << phongc::format(opened.errors());
    runner_ = std::move(*opened).release();
    std::printf("RunTest device: %s\n", runner_->device_name().c_str());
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

TEST_F(RunTest, OpensADeviceAndNamesIt) {
  EXPECT_FALSE(runner_->device_name().empty());
  RecordProperty("device", runner_->device_name());
}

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
    EXPECT_EQ((*colors)[i], (Rgb{static_cast<float>(i), 0, -1})) << "sample " << i;
  }
}

TEST_F(RunTest, SeveralShadersOnOneRunner) {
  const std::vector<Sample> samples{{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}, {{-1, -2, -3}, {0.5f, 0.25f, 0}, {2, 0, 1}}};
  const std::vector<std::pair<std::string, std::array<Rgb, 2>>> cases{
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
  // SPIR-V 1.0 (vulkan1.0) through 1.6 (vulkan1.3). Vulkan 1.1, which the
  // runner needs, takes up to SPIR-V 1.3; a device of an older Vulkan than
  // 1.3 may refuse the newer modules, by name (lavapipe offers Vulkan 1.3:
  // there all run).
  const std::vector<Sample> samples{{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}};
  for (const TargetEnv env : {TargetEnv::Vulkan1_0, TargetEnv::Vulkan1_1, TargetEnv::Vulkan1_2, TargetEnv::Vulkan1_3}) {
    auto spirv = compile_glsl(probe(kLinearBody), ShaderStage::Compute, env);
    ASSERT_TRUE(spirv.ok()) << phongc::format(spirv.errors());
    auto colors = runner_->run(*spirv, samples);
    const bool newer = env == TargetEnv::Vulkan1_2 || env == TargetEnv::Vulkan1_3;
    if (!colors.ok() && newer && !is_lavapipe(runner_->device_name()) &&
        errors_of(colors).find("needs a newer Vulkan than the device's") != std::string::npos) {
      std::printf("%s: %s\n", std::string(name(env)).c_str(), errors_of(colors).c_str());
      continue;
    }
    ASSERT_TRUE(colors.ok()) << name(env) << ": " << phongc::format(colors.errors());
    EXPECT_EQ((*colors)[0], linear(samples[0])) << name(env);
  }
}

TEST_F(RunTest, DoublePrecisionProbe) {
  // Float64 is enabled on the device when it has it (lavapipe does; a device
  // without it refuses the probe by name).
  const auto spirv =
      compile(probe("  dvec3 d = dvec3(s.position.xyz) * 0.5lf + 1.0lf; c = vec3((d - 1.0lf) * 2.0lf);"));
  const std::vector<Sample> samples{{{1, -2, 1024}, {0, 0, 1}, {1, 1, 1}}};
  auto colors = runner_->run(spirv, samples);
  if (!colors.ok() && !is_lavapipe(runner_->device_name()) && colors.errors()[0].id == diag::MissingFeature::def.id)
    GTEST_SKIP() << errors_of(colors);
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
  EXPECT_EQ((*colors)[0], (Rgb{1, -2, 1024}));
}

TEST_F(RunTest, InvalidSpirvIsAnErrorAndTheRunnerStaysUsable) {
  const std::vector<Sample> samples(3);
  const std::vector<std::vector<std::uint32_t>> bad{
      {},
      {spv::MagicNumber, 0},
      {0xdeadbeef, 0x00010000, 0, 1, 0, 0x00020011},
      {spv::MagicNumber, 0x00010300, 0, 100, 0, 0xffff0011},  // Word count past the end.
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
  for (const std::string layout :
       {"local_size_x = 32", "local_size_x = 64, local_size_y = 2", "local_size_x = 32, local_size_x_id = 0"}) {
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
  const auto spirv = compile(probe("  c = s.position.xyz * k;", "local_size_x = 64",
                                   "layout(std140, set = 0, binding = 2) uniform Values { float k; };\n"));
  const std::vector<Sample> samples{{{1, -2, 0.5f}, {}, {}}};
  for (const float k : {3.0f, -0.25f}) {
    auto colors = runner_->run(spirv, samples, bytes_of({k}));
    ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
    EXPECT_EQ((*colors)[0], (Rgb{k, -2 * k, 0.5f * k}));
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
  EXPECT_EQ((*colors)[0], (Rgb{0, 0, 0}));
  // Fewer values than the block: the rest reads zero (offset here).
  colors = runner_->run(spirv, samples, bytes_of({2, 2, 2, 0}));
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
  EXPECT_EQ((*colors)[0], (Rgb{2, 4, 6}));
}

TEST_F(RunTest, OversizedValuesAreAnError) {
  // The device's maxUniformBufferRange (lavapipe's: 65536 bytes), learnt
  // from the error for 16 MiB of values: that much fits, one more byte does not.
  const auto spirv = compile(probe(kScaleOffsetBody, "local_size_x = 64", kScaleOffsetBlock));
  const std::vector<Sample> samples{{{1, 2, 3}, {}, {}}};
  constexpr std::size_t kHuge = std::size_t{1} << 24;
  auto huge = runner_->run(spirv, samples, std::vector<std::byte>(kHuge));
  if (huge.ok() && !is_lavapipe(runner_->device_name()))
    GTEST_SKIP() << runner_->device_name() << " takes 16 MiB of values in one uniform buffer";
  ASSERT_FALSE(huge.ok());
  const std::string said = errors_of(huge);
  const std::string intro = "maxUniformBufferRange is ";
  ASSERT_NE(said.find(intro), std::string::npos) << said;
  const std::size_t limit = std::stoull(said.substr(said.find(intro) + intro.size()));
  if (is_lavapipe(runner_->device_name())) {
    EXPECT_EQ(limit, 65536u);
  }
  std::vector<std::byte> values(limit, std::byte{0});
  const auto ones = bytes_of({1, 1, 1, 0, 0.5f, 0.5f, 0.5f, 0});
  std::copy(ones.begin(), ones.end(), values.begin());
  auto fits = runner_->run(spirv, samples, values);
  ASSERT_TRUE(fits.ok()) << phongc::format(fits.errors());
  EXPECT_EQ((*fits)[0], (Rgb{1.5f, 2.5f, 3.5f}));

  for (const std::size_t size : {limit + 1, kHuge}) {
    values.resize(size);
    auto colors = runner_->run(spirv, samples, values);
    ASSERT_FALSE(colors.ok()) << size;
    EXPECT_NE(errors_of(colors).find(intro + std::to_string(limit) + " bytes"), std::string::npos) << errors_of(colors);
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
  auto spirv_1_0 = compile_glsl(probe(kScaleOffsetBody, "local_size_x = 64", kScaleOffsetBlock), ShaderStage::Compute,
                                TargetEnv::Vulkan1_0);
  ASSERT_TRUE(spirv_1_0.ok()) << phongc::format(spirv_1_0.errors());
  auto colors = runner_->run(*spirv_1_0, {{{1, 2, 3}, {}, {}}}, bytes_of({2, 2, 2, 0, 1, 1, 1, 0}));
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
  EXPECT_EQ((*colors)[0], (Rgb{3, 5, 7}));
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
  auto bad_spirv = runner_->time_dispatches({spv::MagicNumber, 0}, samples, {}, 0, 1);
  ASSERT_FALSE(bad_spirv.ok());
  EXPECT_NE(errors_of(bad_spirv).find("invalid probe SPIR-V"), std::string::npos) << errors_of(bad_spirv);
  auto colors = runner_->run(*linear_, samples);
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
}

// Positions of many magnitudes with long mantissas: about two thirds of their
// thirds are not exact in fp32 (nor in fp64), so fp32 and fp64 results differ.
std::vector<Sample> thirds_samples() {
  std::vector<Sample> samples(1000);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto f = static_cast<float>(i);
    samples[i].position = {f * 0.37f + 0.1f, -f / 7.0f - 1.0f,
                           std::ldexp(1.0f + f * 0.001f, static_cast<int>(i % 60) - 30)};
  }
  return samples;
}

// Vulkan lets x / y be off by 2.5 ulp in fp32, and fp64 division be no
// better than that (its precision is "at least that of single precision").
// lavapipe's divisions are correctly rounded in both (LLVM's IEEE fdiv): there
// the results must be exact.
double division_tolerance(const std::string& device_name, double quotient) {
  if (is_lavapipe(device_name)) return 0;
  const float q = std::fabs(static_cast<float>(quotient));
  return 2.5 * (std::nextafter(q, INFINITY) - q);
}

TEST_F(RunTest, Float64ProbeReturnsTheExactDoubles) {
  // Division is correctly rounded in IEEE double, and lavapipe's fp64 division
  // is: the results are compared bit for bit there, elsewhere to Vulkan's
  // precision (division_tolerance).
  const auto spirv = compile(probe64("  c = dvec3(s.position.xyz) / 3.0lf;"));
  const std::vector<Sample> samples = thirds_samples();
  auto colors = runner_->run(spirv, samples, {}, probe_abi::ColorFormat::Float64);
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
  ASSERT_EQ(colors->size(), samples.size());
  std::uint32_t wrong = 0, unlike_fp32 = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const double expected = double{samples[i].position[k]} / 3.0;
      if (std::fabs((*colors)[i][k] - expected) > division_tolerance(runner_->device_name(), expected) &&
          ++wrong <= 5) {
        ADD_FAILURE() << "sample " << i << "[" << k << "]: " << (*colors)[i][k] << " != " << expected;
      }
      if ((*colors)[i][k] != double{samples[i].position[k] / 3.0f}) ++unlike_fp32;
    }
  }
  EXPECT_EQ(wrong, 0u);
  // Really fp64: most results are not the fp32 quotient (the rest are exact in
  // both). Vulkan would allow doubles no better than floats, but a device
  // giving them fails the fp64 tier's tolerances: this says why, sooner.
  EXPECT_GT(unlike_fp32, 3 * samples.size() / 2);
}

TEST_F(RunTest, Float32ProbeReturnsTheFloatResultWidened) {
  // fp32 division on lavapipe is correctly rounded too (Vulkan allows 2.5 ulp:
  // division_tolerance).
  const auto spirv = compile(probe("  c = s.position.xyz / 3.0;"));
  const std::vector<Sample> samples = thirds_samples();
  auto colors = runner_->run(spirv, samples);
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
  ASSERT_EQ(colors->size(), samples.size());
  std::uint32_t wrong = 0, unlike_fp64 = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& p = samples[i].position;
    const Rgb expected = widen({p[0] / 3.0f, p[1] / 3.0f, p[2] / 3.0f});
    bool within = true;
    for (int k = 0; k < 3; ++k)
      within =
          within && std::fabs((*colors)[i][k] - expected[k]) <= division_tolerance(runner_->device_name(), expected[k]);
    if (!within && ++wrong <= 5) ADD_FAILURE() << "sample " << i;
    for (int k = 0; k < 3; ++k) unlike_fp64 += (*colors)[i][k] != double{p[k]} / 3.0;
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_GT(unlike_fp64, 3 * samples.size() / 2);  // Widened floats, not doubles.
}

TEST_F(RunTest, FormatsAlternateOnOneRunner) {
  // The colours buffer is reused and regrown across formats and sizes; the
  // "unwritten" check holds for each.
  const auto spirv64 = compile(probe64("  c = dvec3(s.position.xyz) * 0.5lf + double(i);"));
  for (const std::uint32_t count : {100u, 5000u, 3000u, 20000u}) {
    const std::vector<Sample> samples = grid_samples(count);
    auto wide = runner_->run(spirv64, samples, {}, probe_abi::ColorFormat::Float64);
    ASSERT_TRUE(wide.ok()) << phongc::format(wide.errors());
    auto narrow = runner_->run(*linear_, samples);
    ASSERT_TRUE(narrow.ok()) << phongc::format(narrow.errors());
    ASSERT_EQ(wide->size(), count);
    ASSERT_EQ(narrow->size(), count);
    std::uint32_t wrong = 0;
    for (std::uint32_t i = 0; i < count; ++i) {
      Rgb expected{};
      for (int k = 0; k < 3; ++k) expected[k] = double{samples[i].position[k]} * 0.5 + i;
      if ((*wide)[i] != expected && ++wrong <= 5) ADD_FAILURE() << "fp64, " << count << " samples: sample " << i;
      if ((*narrow)[i] != linear(samples[i]) && ++wrong <= 5) ADD_FAILURE() << "fp32, " << count << ": sample " << i;
    }
    EXPECT_EQ(wrong, 0u) << count;
  }
}

TEST_F(RunTest, Float64ProbeThatSkipsSamplesIsReported) {
  const std::string glsl =
      "#version 450\n"
      "layout(local_size_x = 64) in;\n"
      "layout(std430, set = 0, binding = 1) writeonly buffer Colors { dvec4 colors[]; };\n"
      "layout(push_constant) uniform Push { uint count; } pc;\n"
      "void main() {\n"
      "  uint i = gl_GlobalInvocationID.x;\n"
      "  if (i >= pc.count || i % 3u == 1u) return;\n"
      "  colors[i] = dvec4(1.0lf);\n"
      "}\n";
  auto colors = runner_->run(compile(glsl), std::vector<Sample>(90), {}, probe_abi::ColorFormat::Float64);
  ASSERT_FALSE(colors.ok());
  EXPECT_NE(errors_of(colors).find("30 of 90"), std::string::npos) << errors_of(colors);
  EXPECT_NE(errors_of(colors).find("sample 1)"), std::string::npos) << errors_of(colors);
  // The fp32 sentinel left by an earlier run is not mistaken for colours either.
  ASSERT_TRUE(runner_->run(*linear_, std::vector<Sample>(90)).ok());
  colors = runner_->run(compile(glsl), std::vector<Sample>(90), {}, probe_abi::ColorFormat::Float64);
  ASSERT_FALSE(colors.ok());
  EXPECT_NE(errors_of(colors).find("30 of 90"), std::string::npos) << errors_of(colors);
}

TEST_F(RunTest, ColourFormatMustMatchTheProbe) {
  const std::vector<Sample> samples(4);
  auto as_64 = runner_->run(*linear_, samples, {}, probe_abi::ColorFormat::Float64);
  ASSERT_FALSE(as_64.ok());
  EXPECT_NE(errors_of(as_64).find("writes its colours (binding 1) as ColorFormat::Float32 (vec4 colors[], 16 bytes "
                                  "per sample), but was run for ColorFormat::Float64"),
            std::string::npos)
      << errors_of(as_64);
  const auto spirv64 = compile(probe64("  c = dvec3(s.position.xyz);"));
  auto as_32 = runner_->run(spirv64, samples);
  ASSERT_FALSE(as_32.ok());
  EXPECT_NE(errors_of(as_32).find("as ColorFormat::Float64 (dvec4 colors[], 32 bytes per sample), but was run for "
                                  "ColorFormat::Float32"),
            std::string::npos)
      << errors_of(as_32);
  auto timed = runner_->time_dispatches(spirv64, samples, {}, 0, 1);
  ASSERT_FALSE(timed.ok());
  EXPECT_NE(errors_of(timed).find("but was run for ColorFormat::Float32"), std::string::npos) << errors_of(timed);
  auto timed64 = runner_->time_dispatches(spirv64, grid_samples(100000), {}, 1, 2, probe_abi::ColorFormat::Float64);
  ASSERT_TRUE(timed64.ok()) << errors_of(timed64);
  EXPECT_EQ(timed64->seconds.size(), 2u);
}

TEST_F(RunTest, Float16ArithmeticProbeWritesVec4) {
  // fp16 probes compute in float16_t and write vec4 (ColorFormat::Float32).
  // Each result below is the same under either rounding Vulkan allows for fp16
  // (RTE or RTZ), and differs from the fp32 one.
  const std::string glsl =
      "#version 450\n"
      "#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require\n" +
      probe(
          "  f16vec3 h = f16vec3(s.position.xyz);\n"
          "  c = vec3(h * float16_t(0.5) - float16_t(1.0) + f16vec3(s.normal.xyz));")
          .substr(std::string("#version 450\n").size());
  const auto spirv = compile(glsl);
  const auto module = spirv::read_module(spirv);
  ASSERT_TRUE(module.ok()) << phongc::format(module.errors());
  const auto capabilities = module->capabilities();
  EXPECT_NE(std::find(capabilities.begin(), capabilities.end(), spv::Capability::Float16), capabilities.end())
      << "no Float16";
  const std::vector<Sample> samples{
      {{1, -2.5f, 2049}, {0, 0, 0}, {}},             // 2049 is 2048 in fp16.
      {{4, 4, 4}, {0.0004f, 0.0004f, 0.0004f}, {}},  // 1 + 0.0004 is 1 in fp16.
      {{-6, 0.125f, 100}, {0.25f, -0.5f, 0}, {}},
  };
  auto colors = runner_->run(spirv, samples);
  ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
  ASSERT_EQ(colors->size(), samples.size());
  EXPECT_EQ((*colors)[0], (Rgb{-0.5, -2.25, 1023}));
  EXPECT_EQ((*colors)[1], (Rgb{1, 1, 1}));
  EXPECT_EQ((*colors)[2], (Rgb{-3.75, -1.4375, 49}));
}

// Inserts `OpCapability capability` after the module's first instruction
// (OpCapability Shader in glslang's output): capabilities come first in a
// module, so the result is still well-formed.
std::vector<std::uint32_t> with_capability(std::vector<std::uint32_t> spirv, spv::Capability capability) {
  const auto module = spirv::read_module(spirv);
  EXPECT_TRUE(module.ok()) << phongc::format(module.errors());
  if (!module.ok()) return spirv;
  const spirv::Instruction& first = module->instructions.at(0);
  EXPECT_EQ(first.opcode, spv::Op::OpCapability) << "the first instruction is not an OpCapability";
  constexpr std::uint32_t kWordCount = 2;  // The opcode word and the capability.
  const auto after_first = spirv.begin() + static_cast<std::ptrdiff_t>(first.word_index + first.words.size());
  spirv.insert(after_first, {kWordCount << spv::WordCountShift | static_cast<std::uint32_t>(spv::Op::OpCapability),
                             static_cast<std::uint32_t>(capability)});
  return spirv;
}

// A pipeline lavapipe runs without a word, but the specification forbids:
// the shader's push constants (36 bytes) exceed the layout's range (probe_abi:
// 4 bytes). spirv_check does not look at push constants, so only the
// validation layer can catch it, and the run must fail naming the VUID.
TEST(RunValidation, ABrokenPipelineFailsWithItsVuid) {
  auto opened = ProbeRunner::open("", /*validation=*/true);
  ASSERT_TRUE(opened.ok()) << phongc::format(opened.errors());
  ASSERT_TRUE((*opened)->validating());
  std::string glsl = probe(kLinearBody + "\n  c.x += float(pc.extra[i % 8u]);");
  const std::string push = "layout(push_constant) uniform Push { uint count; } pc;\n";
  glsl.replace(glsl.find(push), push.size(), "layout(push_constant) uniform Push { uint count; uint extra[8]; } pc;\n");
  const auto spirv = compile(glsl);
  const std::vector<Sample> samples{{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}};
  auto colors = (*opened)->run(spirv, samples);
  ASSERT_FALSE(colors.ok());
  EXPECT_EQ(colors.errors()[0].id, diag::ValidationError::def.id);
  EXPECT_EQ(exit_status(colors.errors()), 1);
  EXPECT_NE(errors_of(colors).find("VUID-VkComputePipelineCreateInfo-layout-"), std::string::npos) << errors_of(colors);
  // The same runner goes on: a valid probe runs clean afterwards.
  auto fine = (*opened)->run(compile(probe(kLinearBody)), samples);
  EXPECT_TRUE(fine.ok()) << errors_of(fine);
  // Without validation, lavapipe runs the broken one: what the layer is for.
  // Another driver may do anything with it (it is undefined behaviour), so
  // only lavapipe is asked to.
  if (!is_lavapipe((*opened)->device_name())) return;
  auto unchecked = ProbeRunner::open("", /*validation=*/false);
  ASSERT_TRUE(unchecked.ok());
  EXPECT_TRUE((*unchecked)->run(spirv, samples).ok());
}

TEST_F(RunTest, CapabilityTheDeviceLacksIsAClearError) {
  // lavapipe offers every feature of run_detail::Feature but storageInputOutput16
  // (capability StorageInputOutput16, core SPIR-V from 1.3), so a compute probe declaring it
  // (and using nothing of it: still valid SPIR-V) cannot run. A device that
  // offers it runs the probe: this test then has no lack to show.
  auto compiled = compile_glsl(probe(kLinearBody), ShaderStage::Compute, TargetEnv::Vulkan1_1);
  ASSERT_TRUE(compiled.ok()) << phongc::format(compiled.errors());
  const auto spirv = with_capability(*compiled, spv::Capability::StorageInputOutput16);
  const std::string expected =
      "the shader needs storageInputOutput16 (SPIR-V capability StorageInputOutput16), which \"" +
      runner_->device_name() + "\" does not offer";
  const std::vector<Sample> samples{{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}};
  auto colors = runner_->run(spirv, samples);
  if (colors.ok() && !is_lavapipe(runner_->device_name()))
    GTEST_SKIP() << runner_->device_name() << " offers storageInputOutput16, the feature lavapipe lacks";
  ASSERT_FALSE(colors.ok());
  EXPECT_EQ(errors_of(colors).find("invalid probe SPIR-V"), std::string::npos) << errors_of(colors);
  EXPECT_NE(errors_of(colors).find(expected), std::string::npos) << errors_of(colors);
  // A device's lack is the device's kind: exit 1, never "a phongc bug" (3).
  EXPECT_EQ(colors.errors()[0].id, diag::MissingFeature::def.id);
  EXPECT_EQ(colors.errors()[0].kind, DiagnosticKind::Device);
  EXPECT_EQ(exit_status(colors.errors()), 1);
  auto timed = runner_->time_dispatches(spirv, samples, {}, 0, 1);
  ASSERT_FALSE(timed.ok());
  EXPECT_NE(errors_of(timed).find(expected), std::string::npos) << errors_of(timed);

  // The same module with a capability lavapipe has (StorageBuffer16BitAccess)
  // runs; another device may lack that one too, and must then say so.
  auto fine = runner_->run(with_capability(*compiled, spv::Capability::StorageBuffer16BitAccess), samples);
  if (!fine.ok() && !is_lavapipe(runner_->device_name())) {
    EXPECT_EQ(fine.errors()[0].id, diag::MissingFeature::def.id) << errors_of(fine);
    return;
  }
  ASSERT_TRUE(fine.ok()) << phongc::format(fine.errors());
  EXPECT_EQ((*fine)[0], linear(samples[0]));
}

TEST_F(RunTest, ProbesUsingEachOfferedFeatureRun) {
  // One probe per feature the runner enables, each using it for real; lavapipe
  // offers all of these, another device may refuse some (by name). The storage cases alias the samples buffer (binding
  // 0) or read the zero-filled values block (binding 2) with narrow types.
  const std::string extensions =
      "#extension GL_EXT_shader_explicit_arithmetic_types : require\n"
      "#extension GL_EXT_shader_16bit_storage : require\n"
      "#extension GL_EXT_shader_8bit_storage : require\n";
  const auto with_extensions = [&](std::string glsl) {
    return glsl.insert(std::string("#version 450\n").size(), extensions);
  };
  const std::vector<Sample> samples{{{3, -2, 100}, {}, {}}};  // 3.0f is 0x40400000.
  struct Case {
    spv::Capability capability;  // One the probe must declare.
    std::string declarations, body;
    Rgb expected;
  };
  const std::vector<Case> cases{
      {spv::Capability::Int64,
       "",
       "  i64vec3 v = i64vec3(s.position.xyz) * 4294967296l; c = vec3(v >> 32);",
       {3, -2, 100}},
      {spv::Capability::Int16,
       "",
       "  i16vec3 v = i16vec3(s.position.xyz) * int16_t(300); c = vec3(v);",
       {900, -600, 30000}},
      {spv::Capability::Int8, "", "  i8vec3 v = i8vec3(s.position.xyz) + int8_t(20); c = vec3(v);", {23, 18, 120}},
      {spv::Capability::Float64, "", "  dvec3 v = dvec3(s.position.xyz) / 3.0lf; c = vec3(v * 3.0lf);", {3, -2, 100}},
      {spv::Capability::Float16,
       "",
       "  f16vec3 v = f16vec3(s.position.xyz) * float16_t(0.25); c = vec3(v);",
       {0.75, -0.5, 25}},
      {spv::Capability::StorageBuffer16BitAccess,
       "layout(std430, set = 0, binding = 0) readonly buffer S16 { uint16_t halves[]; };\n",
       "  c = vec3(float(halves[1]), float(halves[0]), 0.0);",
       {0x4040, 0, 0}},
      {spv::Capability::StorageBuffer8BitAccess,
       "layout(std430, set = 0, binding = 0) readonly buffer S8 { uint8_t bytes[]; };\n",
       "  c = vec3(float(bytes[3]), float(bytes[2]), float(bytes[1]));",
       {0x40, 0x40, 0}},
      {spv::Capability::UniformAndStorageBuffer16BitAccess,
       "layout(std140, set = 0, binding = 2) uniform V16 { f16vec4 h; };\n",
       "  c = s.position.xyz + vec3(h.xyz);",
       {3, -2, 100}},
      {spv::Capability::UniformAndStorageBuffer8BitAccess,
       "layout(std140, set = 0, binding = 2) uniform V8 { i8vec4 b; };\n",
       "  c = s.position.xyz + vec3(b.xyz);",
       {3, -2, 100}},
  };
  for (const Case& test : cases) {
    const auto spirv = compile(with_extensions(probe(test.body, "local_size_x = 64", test.declarations)));
    const auto module = spirv::read_module(spirv);
    ASSERT_TRUE(module.ok()) << test.body << ": " << phongc::format(module.errors());
    const auto capabilities = module->capabilities();
    EXPECT_NE(std::find(capabilities.begin(), capabilities.end(), test.capability), capabilities.end())
        << test.body << " does not declare capability " << static_cast<std::uint32_t>(test.capability);
    auto colors = runner_->run(spirv, samples);
    if (!colors.ok() && !is_lavapipe(runner_->device_name()) && colors.errors()[0].id == diag::MissingFeature::def.id) {
      std::printf("not offered: %s\n", errors_of(colors).c_str());  // Refused by name, as it must be.
      continue;
    }
    ASSERT_TRUE(colors.ok()) << test.body << ": " << phongc::format(colors.errors());
    EXPECT_EQ((*colors)[0], test.expected) << test.body;
  }
}

// The version the check compares is the header's, as the reader has it: a
// Vulkan 1.1 module (SPIR-V 1.3) on a Vulkan 1.0 device, and a word 1 whose
// reserved bytes are set, are both refused with what is wrong.
TEST(SpirvCheckTest, VersionTheDeviceCannotTakeIsNamed) {
  auto spirv = compile_glsl(probe(kLinearBody), ShaderStage::Compute, TargetEnv::Vulkan1_1);
  ASSERT_TRUE(spirv.ok()) << phongc::format(spirv.errors());
  run_detail::ShaderSupport support;
  support.device_name = "Test Device";
  support.vulkan_version = vulkan_api_version(TargetEnv::Vulkan1_0);
  auto too_new = run_detail::check_probe_spirv(*spirv, support);
  ASSERT_FALSE(too_new.ok());
  EXPECT_EQ(too_new.errors()[0].id, diag::ProbeSpirvInvalid::def.id);
  EXPECT_NE(
      errors_of(too_new).find("SPIR-V 1.3 needs a newer Vulkan than the device's 1.0, which takes SPIR-V 1.0 at most"),
      std::string::npos)
      << errors_of(too_new);
  support.vulkan_version = vulkan_api_version(TargetEnv::Vulkan1_1);
  auto reserved = *spirv;
  reserved.at(1) |= 0xffu;  // The byte below the minor version, which must be 0.
  auto not_a_version = run_detail::check_probe_spirv(reserved, support);
  ASSERT_FALSE(not_a_version.ok());
  EXPECT_NE(errors_of(not_a_version).find("word 1 (0x000103ff) is not a SPIR-V version"), std::string::npos)
      << errors_of(not_a_version);
}

TEST(SpirvCheckTest, FeatureNotOfferedOrNotEnabledIsNamed) {
  auto spirv =
      compile_glsl(probe("  c = vec3(dvec3(s.position.xyz) * 2.0lf);"), ShaderStage::Compute, TargetEnv::Vulkan1_1);
  ASSERT_TRUE(spirv.ok()) << phongc::format(spirv.errors());
  run_detail::ShaderSupport support;
  support.device_name = "Test Device";
  support.vulkan_version = vulkan_api_version(TargetEnv::Vulkan1_1);
  auto missing = run_detail::check_probe_spirv(*spirv, support);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(errors_of(missing).find(
                "the shader needs shaderFloat64 (SPIR-V capability Float64), which \"Test Device\" does not offer"),
            std::string::npos)
      << errors_of(missing);
  support[run_detail::Feature::ShaderFloat64].offered = true;
  auto not_enabled = run_detail::check_probe_spirv(*spirv, support);
  ASSERT_FALSE(not_enabled.ok());
  EXPECT_NE(errors_of(not_enabled).find("which \"Test Device\" offers but the runner did not enable"),
            std::string::npos)
      << errors_of(not_enabled);
  support[run_detail::Feature::ShaderFloat64].enabled = true;
  auto fine = run_detail::check_probe_spirv(*spirv, support);
  ASSERT_TRUE(fine.ok()) << errors_of(fine);
  EXPECT_NE(std::find(fine->capabilities.begin(), fine->capabilities.end(),
                      static_cast<std::uint32_t>(spv::Capability::Float64)),
            fine->capabilities.end());
  // Every feature has a name (spirv_check.cpp's static_assert: each has one capability).
  for (std::size_t f = 0; f < run_detail::kFeatureCount; ++f) {
    const char* feature = run_detail::feature_name(static_cast<run_detail::Feature>(f));
    EXPECT_STRNE(feature, "");
    EXPECT_STRNE(feature, "(unknown feature)");
  }
}

TEST(RunOpenTest, FilterMatchingNothingListsDevices) {
  auto opened = ProbeRunner::open("no-such-device-xyz");
  ASSERT_FALSE(opened.ok());
  const std::string message = phongc::format(opened.errors());
  EXPECT_NE(message.find("no-such-device-xyz"), std::string::npos) << message;
  // Among the devices listed, the one an empty filter opens.
  auto first = ProbeRunner::open();
  ASSERT_TRUE(first.ok()) << phongc::format(first.errors());
  EXPECT_NE(message.find((*first)->device_name()), std::string::npos) << message;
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
  EXPECT_TRUE(ProbeRunner::open().ok()) << "the environment restored, the device is back";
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
    auto opened = ProbeRunner::open();
    ASSERT_TRUE(opened.ok()) << phongc::format(opened.errors());
    auto colors = (*opened)->run(spirv, samples);
    ASSERT_TRUE(colors.ok()) << phongc::format(colors.errors());
    EXPECT_EQ((*colors)[0], (Rgb{30, 36, 42}));
  }
}

// `check` runs the probe on the renderer's device (one instance, one
// device): the same exact colours, and either may be closed first.
TEST(RunOnTheRenderersDevice, AProbeRunnerSharesTheDeviceAndOutlivesTheRenderer) {
  auto renderer = Renderer::open();
  ASSERT_TRUE(renderer.ok()) << errors_of(renderer);
  auto runner = (*renderer)->probe_runner();
  ASSERT_TRUE(runner.ok()) << errors_of(runner);
  EXPECT_EQ((*runner)->device_name(), (*renderer)->device_name());
  EXPECT_EQ((*runner)->validating(), (*renderer)->validating());
  const std::vector<Sample> samples{{{1, 2, 3}, {0, 0, 1}, {1, 1, 1}},
                                    {{-1.5f, -2.25f, -1000}, {-0.5f, 0.125f, -4}, {0.25f, -0.75f, 2}}};
  const auto spirv = compile(probe(kLinearBody));
  auto colors = (*runner)->run(spirv, samples);
  ASSERT_TRUE(colors.ok()) << errors_of(colors);
  for (std::size_t i = 0; i < samples.size(); ++i) EXPECT_EQ((*colors)[i], linear(samples[i])) << i;
  (*renderer).reset();
  colors = (*runner)->run(spirv, samples);
  ASSERT_TRUE(colors.ok()) << errors_of(colors);
  EXPECT_EQ((*colors)[1], linear(samples[1]));
}

}  // namespace
}  // namespace phongc
