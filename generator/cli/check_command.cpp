// phongc check SCENE.json...: build both shaders, run the probe over the
// built-in spread, compare with the reference. One line per scene.
#include <fmt/format.h>

#include <memory>

#include "cli/commands.h"
#include "cli/support.h"
#include "compare/spread.h"
#include "load/load.h"

namespace phongc::cli {
namespace {

struct CheckArguments {
  std::vector<std::string> scenes;
  DeviceFlags device;
  BuildFlags flags;
};

// Returns the scene's status; prints its line.
int check_one(const std::string& path, ProbeRunner& runner, const BuildFlags& flags) {
  const BuildOptions options = flags.options();
  auto failed = [&](const std::vector<Diagnostic>& errors) {
    // The scene's line says FAIL whatever went wrong; the diagnostics say what.
    fmt::print("FAIL {}: {}\n", path, errors.empty() ? std::string() : format(errors.front()));
    return fail(errors);
  };
  auto scene = load_scene_file(path);
  if (!scene) return failed(scene.errors());
  auto plan = plan_for(*scene, flags);
  if (!plan) return failed(plan.errors());
  // The vertex and fragment shaders are not run (the probe runs the same
  // function), but they must compile, link with each other and validate.
  if (auto graphics = build_graphics_shaders(*plan, options); !graphics) return failed(graphics.errors());
  auto result = verify(*scene, *plan, sample_spread(*scene), runner, options);
  if (!result) return failed(result.errors());
  const Comparison& c = result->comparison;
  // A sample passes within the stated tolerance and within its propagated bound.
  const bool passed = c.passed() && result->outside_bound == 0;
  fmt::print("{} {}: {} samples, max abs error {:.3g}, max rel error {:.3g}, worst at {:.3g} of tolerance, "
             "{:.3g} of bound{}\n",
             passed ? "PASS" : "FAIL", path, c.samples, c.max_abs_error, c.max_rel_error, c.worst_ratio,
             result->worst_bound_ratio,
             passed ? "" : fmt::format(" ({} out of tolerance, {} out of bound, {} not finite, worst sample {})",
                                       c.failures, result->outside_bound, c.non_finite, c.worst_sample));
  return passed ? kSuccess : kCheckFailed;
}

int check(const CheckArguments& args) {
  auto runner = args.device.open();
  if (!runner) return fail(runner.errors());
  fmt::print("device: {}{}\n", (*runner)->device_name(),
             (*runner)->validating() ? " (under VK_LAYER_KHRONOS_validation)" : "");
  int worst = kSuccess, passed = 0;
  for (const auto& path : args.scenes) {
    const int status = check_one(path, **runner, args.flags);
    report_validation_warnings(**runner);
    if (status == kSuccess) ++passed;
    worst = std::max(worst, status);
  }
  fmt::print("{} passed, {} failed\n", passed, args.scenes.size() - passed);
  return worst;
}

}  // namespace

void add_check_command(CLI::App& app, int& status) {
  auto args = std::make_shared<CheckArguments>();
  CLI::App* command = app.add_subcommand("check", "Validate and run every scene on Vulkan against the reference");
  command->add_option("scenes", args->scenes, "Scene files (JSON)")->required();
  args->device.add_to(*command);
  args->flags.add_to(*command);
  command->callback([args, &status] { status = check(*args); });
}

}  // namespace phongc::cli
