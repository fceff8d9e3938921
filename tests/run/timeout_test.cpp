// Work past its timeout (run.h set_timeout): a probe that deliberately runs
// for many seconds, under a timeout of one. The call fails at once with its
// diagnostic, nothing waits for the device (closing the runner included),
// and the next run goes on on a new device.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "common/diagnostic.h"
#include "common/limits.h"
#include "compile/compile.h"
#include "run/device.h"
#include "run/render.h"
#include "run/run.h"
#include "support/test_probe.h"

namespace phongc {
namespace {

using Clock = std::chrono::steady_clock;
using Rgb = std::array<double, 3>;

// `body` with the run-time values block `values`.
std::string probe(const std::string& values, const std::string& body) {
  return testing_support::test_probe(body, "local_size_x = 64", values);
}

// Each sample runs `steps` rounds of a non-linear integer hash, the count
// from the uniform buffer, so no compiler can fold or bound it. llvmpipe
// stops a loop (nested ones included) after 65535 iterations, so the time
// comes from the number of samples.
const std::string kLongProbe = probe("layout(std140, set = 0, binding = 2) uniform Values { uint steps; };\n",
                                     "  uint h = uint(s.position.x);\n"
                                     "  for (uint k = 0u; k < steps; ++k) {\n"
                                     "    h = (h ^ (h >> 13u)) * 0x5bd1e995u + k;\n"
                                     "    h = (h ^ (h >> 15u)) * 0x27d4eb2du + k;\n"
                                     "    h = (h ^ (h >> 13u)) * 0x5bd1e995u + k;\n"
                                     "    h = (h ^ (h >> 15u)) * 0x27d4eb2du + k;\n"
                                     "  }\n"
                                     "  c = vec3(float(h & 255u));");
constexpr std::uint32_t kMaxLoop = 65535;
// Samples enough for many seconds of it (llvmpipe runs them on every core),
// far longer than the timeout, but bounded: an abandoned dispatch keeps the
// driver's threads busy until it ends or the process exits.
std::vector<Sample> long_samples() {
  const unsigned cores = std::max(1u, std::min(std::thread::hardware_concurrency(), 64u));
  return std::vector<Sample>(std::size_t{32768} * cores);
}
constexpr auto kTimeout = std::chrono::seconds(1);
// What "at once" means here: the timeout and a device opening, with a margin
// for a loaded machine. A wait for the device would take far longer.
constexpr auto kPromptly = std::chrono::seconds(20);

const std::string kLinearProbe = probe("", "  c = s.position.xyz + 2.0 * s.normal.xyz + 3.0 * s.color.xyz;");
const std::vector<Sample> kSamples{{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}};
const Rgb kLinearFirst{30, 36, 42};  // 1 + 2*4 + 3*7, ...

std::vector<std::uint32_t> compile(const std::string& glsl) {
  auto spirv = compile_glsl(glsl, ShaderStage::Compute);
  EXPECT_TRUE(spirv.ok()) << (spirv.ok() ? "" : format(spirv.errors()));
  return spirv.ok() ? *spirv : std::vector<std::uint32_t>{};
}

std::vector<std::byte> steps(std::uint32_t count) {
  std::vector<std::byte> bytes(16);
  std::memcpy(bytes.data(), &count, sizeof count);
  return bytes;
}

std::string errors_of(const auto& result) { return result.ok() ? std::string("(no error)") : format(result.errors()); }

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Runs the long probe on `runner` under kTimeout and checks that it fails
// with the timeout's diagnostic, promptly.
void expect_timeout(ProbeRunner& runner) {
  runner.set_timeout(kTimeout);
  const auto spirv = compile(kLongProbe);
  const auto start = Clock::now();
  auto colors = runner.run(spirv, long_samples(), steps(kMaxLoop));
  const double took = seconds_since(start);
  ASSERT_FALSE(colors.ok()) << "the long probe finished within the timeout";
  const Diagnostic& error = colors.errors().front();
  EXPECT_EQ(error.id, diag::VulkanCallFailed::def.id) << format(error);
  EXPECT_NE(error.message.find("a probe dispatch did not finish within 1 s"), std::string::npos) << format(error);
  EXPECT_LT(took, std::chrono::duration<double>(kPromptly).count());
  EXPECT_GE(took, 0.9) << "it failed before its timeout";
  std::printf("the timed-out run returned after %.2f s\n", took);
}

void expect_linear_run(ProbeRunner& runner) {
  auto colors = runner.run(compile(kLinearProbe), kSamples);
  ASSERT_TRUE(colors.ok()) << errors_of(colors);
  EXPECT_EQ((*colors)[0], kLinearFirst);
}

TEST(RunTimeout, ADispatchPastItsTimeoutFailsAtOnceAndTheNextRunsOnANewDevice) {
  auto opened = ProbeRunner::open();
  ASSERT_TRUE(opened.ok()) << errors_of(opened);
  ProbeRunner& runner = **opened;
  expect_timeout(runner);

  const auto start = Clock::now();
  expect_linear_run(runner);  // On a new device, under the same timeout.
  EXPECT_TRUE(device_work_abandoned());
  expect_linear_run(runner);
  EXPECT_EQ(runner.timeout(), kTimeout);
  (*opened).reset();  // Nothing it closes waits for the abandoned dispatch.
  EXPECT_LT(seconds_since(start), std::chrono::duration<double>(kPromptly).count());
}

// A creation past its timeout is left to finish on its thread, its device
// marked broken. (lavapipe creates pipelines at once and compiles at the
// first dispatch, so the slow creation here is a stand-in.)
TEST(RunTimeout, APipelineCreationPastItsTimeoutIsLeftBehind) {
  auto opened = run_detail::open_device("", std::nullopt, run_detail::QueueUse::Compute);
  ASSERT_TRUE(opened.ok()) << errors_of(opened);
  const std::shared_ptr<run_detail::Device> device(std::move(*opened));
  const auto start = Clock::now();
  try {
    run_detail::create_pipeline_within(device, kMinDeviceTimeout, "creating a slow pipeline", /*key=*/0,
                                       [](const auto&, const auto&) {
                                         std::this_thread::sleep_for(std::chrono::seconds(2));
                                         return run_detail::TimedPipeline{};
                                       });
    ADD_FAILURE() << "the slow creation was waited for";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("creating a slow pipeline did not finish within 0.1 s"), std::string::npos)
        << e.what();
  }
  EXPECT_LT(seconds_since(start), 1.0) << "the creation was waited for";
  EXPECT_TRUE(device->broken.has_value());
  run_detail::abandon(device);  // Its thread may still use it.
}

// Each abandoned device may keep a core busy until the process ends: after
// kMaxAbandonedDevices no new one is opened, and later runs fail at once.
TEST(RunTimeout, AProcessAbandonsAtMostItsLimitOfDevices) {
  auto opened = ProbeRunner::open();
  ASSERT_TRUE(opened.ok()) << errors_of(opened);
  ProbeRunner& runner = **opened;
  for (std::size_t i = 0; i < kMaxAbandonedDevices; ++i) expect_timeout(runner);
  const auto start = Clock::now();
  auto colors = runner.run(compile(kLinearProbe), kSamples);
  ASSERT_FALSE(colors.ok()) << "a new device was opened past the limit";
  EXPECT_EQ(colors.errors().front().id, diag::RunnerBroken::def.id) << errors_of(colors);
  EXPECT_NE(colors.errors().front().message.find("this process has abandoned 3 devices, the most it abandons"),
            std::string::npos)
      << errors_of(colors);
  EXPECT_LT(seconds_since(start), 1.0);
  EXPECT_FALSE(runner.run(compile(kLinearProbe), kSamples).ok()) << "the limit holds for every later run";
}

TEST(RunTimeout, ClosingARunnerRightAfterATimeoutDoesNotWait) {
  auto opened = ProbeRunner::open();
  ASSERT_TRUE(opened.ok()) << errors_of(opened);
  expect_timeout(**opened);
  const auto start = Clock::now();
  (*opened).reset();
  EXPECT_LT(seconds_since(start), 1.0) << "closing waited for the device";
}

// check's probe runner shares the renderer's device: after the probe broke
// it, the renderer goes on on a new device, and so does a runner it gives.
TEST(RunTimeout, ARendererWhoseSharedDeviceBrokeGoesOnOnANewOne) {
  auto renderer = Renderer::open();
  ASSERT_TRUE(renderer.ok()) << errors_of(renderer);
  (*renderer)->set_timeout(kTimeout);
  auto runner = (*renderer)->probe_runner();
  ASSERT_TRUE(runner.ok()) << errors_of(runner);
  EXPECT_EQ((*runner)->timeout(), kTimeout) << "the runner takes the renderer's timeout";
  expect_timeout(**runner);

  const auto start = Clock::now();
  auto another = (*renderer)->probe_runner();
  ASSERT_TRUE(another.ok()) << errors_of(another);
  expect_linear_run(**another);
  (*renderer).reset();
  (*runner).reset();
  EXPECT_LT(seconds_since(start), std::chrono::duration<double>(kPromptly).count());
}

TEST(RunTimeout, TheTimeoutIsClampedToWhatItTakes) {
  auto opened = ProbeRunner::open();
  ASSERT_TRUE(opened.ok()) << errors_of(opened);
  EXPECT_EQ((*opened)->timeout(), kDefaultDeviceTimeout);
  (*opened)->set_timeout(std::chrono::nanoseconds(0));
  EXPECT_EQ((*opened)->timeout(), kMinDeviceTimeout);
  (*opened)->set_timeout(std::chrono::hours(1000));
  EXPECT_EQ((*opened)->timeout(), kMaxDeviceTimeout);
  // A short timeout that the work fits in changes nothing.
  (*opened)->set_timeout(std::chrono::seconds(30));
  expect_linear_run(**opened);
}

}  // namespace
}  // namespace phongc
