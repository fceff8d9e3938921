// --timeout on run, check and render: a scene whose shader lavapipe takes
// far longer than the timeout to compile and run ends with P3005 and the
// process exits at once (nothing waits for the abandoned device); check goes
// on with the next scene on a new device; a bad value is a usage error.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_fixture.h"

namespace phongc {
namespace {

using testing_support::Cli;
using testing_support::Outcome;
using Clock = std::chrono::steady_clock;

// 256 point lights in fp16, whose arithmetic lavapipe does in software:
// lavapipe compiles (at the first dispatch or draw: llvmpipe JIT-compiles a
// shader when first used) and runs its shader for far longer than a second,
// while phongc builds it in a few.
std::string slow_scene() {
  nlohmann::json lights = nlohmann::json::array();
  for (int j = 0; j < 256; ++j) {
    lights.push_back({{"position", {2.5 * std::cos(j * 0.1), 0.5 * (j % 4 - 1.5), 2.5 * std::sin(j * 0.1)}},
                      {"diffuse", {0.01, 0.012, 0.011}},
                      {"specular", {0.005, 0.005, 0.005}}});
  }
  const nlohmann::json scene{
      {"camera", {0, 1.5, 5}},
      {"material", {{"diffuse", {0.7, 0.6, 0.5}}, {"specular", {0.5, 0.5, 0.4}}, {"shininess", 12.5}}},
      {"precision", "fp16"},
      {"point_lights", lights}};
  return scene.dump();
}

const std::string kOneSample = R"({"samples": [{"position": [0, 0, 0], "normal": [0, 0, 1]}]})";
// A shader compiled before would be read from Mesa's cache, in no time.
const std::string kNoShaderCache = "MESA_SHADER_CACHE_DISABLE=true";
// The build, the timeout and a device opening, with a wide margin for a
// loaded machine; a wait for the abandoned work would take minutes.
constexpr double kPromptly = 30;
// Under AddressSanitizer phongc's own build of the scene takes several times
// longer while lavapipe, not instrumented, does not: the time would no longer
// tell a prompt exit from a wait, so only the Release suite checks it.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kTimesTheExit = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kTimesTheExit = false;
#else
constexpr bool kTimesTheExit = true;
#endif
#else
constexpr bool kTimesTheExit = true;
#endif

class CliTimeout : public Cli {
 protected:
  // phongc with `args`, timed.
  Outcome timed(const std::string& args, double& seconds) const {
    const auto start = Clock::now();
    Outcome o = phongc(args, kNoShaderCache);
    seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return o;
  }
};

TEST_F(CliTimeout, RunPastItsTimeoutFailsWithP3005AndExitsAtOnce) {
  write("slow.json", slow_scene());
  write("samples.json", kOneSample);
  double seconds = 0;
  const Outcome o = timed("run slow.json --samples samples.json --timeout 1", seconds);
  EXPECT_EQ(o.status, 1) << o.err;  // A device error.
  EXPECT_NE(o.err.find(" [P3005]"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("did not finish within 1 s"), std::string::npos) << o.err;
  EXPECT_EQ(o.out, "");
  if (kTimesTheExit) {
    EXPECT_LT(seconds, kPromptly);
  }
  std::printf("phongc run exited after %.2f s\n", seconds);
}

TEST_F(CliTimeout, CheckGoesOnWithTheNextSceneOnANewDevice) {
  write("slow.json", slow_scene());
  double seconds = 0;
  const Outcome o = timed("check slow.json " + example("studio") + " --no-render --timeout 1", seconds);
  EXPECT_EQ(o.status, 1) << o.out << o.err;
  // The line states what went wrong, not a second `file: error:` line for a matcher to count.
  EXPECT_NE(o.out.find("FAIL slow.json: "), std::string::npos) << o.out;
  EXPECT_EQ(o.out.find("FAIL slow.json: phongc: error:"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find(" [P3005]\n"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("PASS " + example("studio") + ": "), std::string::npos) << o.out << o.err;
  EXPECT_NE(o.out.find("1 passed, 1 failed"), std::string::npos) << o.out;
  EXPECT_EQ(o.err.find("P3006"), std::string::npos) << "a later scene failed for the earlier one: " << o.err;
  if (kTimesTheExit) {
    EXPECT_LT(seconds, kPromptly);
  }
  std::printf("phongc check exited after %.2f s\n", seconds);
}

TEST_F(CliTimeout, RenderPastItsTimeoutFailsWithP3005AndWritesNothing) {
  write("slow.json", slow_scene());
  double seconds = 0;
  const Outcome o = timed("render slow.json -o out.png --width 16 --height 16 --timeout 1", seconds);
  EXPECT_EQ(o.status, 1) << o.out << o.err;
  EXPECT_NE(o.err.find(" [P3005]"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("did not finish within 1 s"), std::string::npos) << o.err;
  EXPECT_EQ(files_in_dir(), 1u) << "only the scene";
  if (kTimesTheExit) {
    EXPECT_LT(seconds, kPromptly);
  }
  std::printf("phongc render exited after %.2f s\n", seconds);
}

TEST_F(CliTimeout, TheTimeoutIsAPositiveNumberOfSecondsWithinTheMaximum) {
  write("samples.json", kOneSample);
  for (const std::string& command : {"run " + example("studio") + " --samples samples.json",
                                     "check " + example("studio"), "render " + example("studio") + " -o out.png"}) {
    for (const char* bad : {"0", "0.09", "-1", "abc", "86401", "inf", "nan", "1e400", "2s", "''"}) {
      const Outcome o = phongc(command + " --timeout " + bad);
      EXPECT_EQ(o.status, 2) << command << " --timeout " << bad << ": " << o.err;
      EXPECT_NE(o.err.find("error: --timeout: "), std::string::npos) << o.err;
      EXPECT_NE(o.err.find("at most 86400"), std::string::npos) << o.err;
    }
    // Work that fits the timeout runs as without it.
    const Outcome o = phongc(command + " --timeout 60.5");
    EXPECT_EQ(o.status, 0) << command << ": " << o.out << o.err;
  }
  EXPECT_EQ(files_in_dir(), 2u) << "samples.json and render's out.png";
}

}  // namespace
}  // namespace phongc
