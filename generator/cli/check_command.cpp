// phongc check SCENE.json...: build both shaders, run the probe over the
// built-in spread, compare with the reference, then render the scene's
// shaders on the sphere and the floor and check every pixel. One line per
// scene.
#include <fmt/format.h>

#include <memory>

#include "cli/commands.h"
#include "cli/support.h"
#include "compare/spread.h"
#include "load/load.h"
#include "mesh/mesh.h"
#include "pipeline/render_check.h"

namespace phongc::cli {
namespace {

struct CheckArguments {
  std::vector<std::string> scenes;
  DeviceFlags device;
  BuildFlags flags;
  bool no_render = false;
};

// What the renders of one scene gave: 64x64, the sphere and the floor (a
// grazing view from most cameras), every covered pixel against its bound.
struct RenderSummary {
  std::size_t sphere_pixels = 0, floor_pixels = 0, outside = 0;
  double worst = 0;
};

Result<RenderSummary> check_renders(const Scene& scene, const Plan& plan, Renderer& renderer,
                                    const BuildOptions& options) {
  RenderSettings settings;
  settings.width = settings.height = 64;
  RenderSummary summary;
  for (const bool floor : {false, true}) {
    auto r = render_and_verify(scene, plan, floor ? floor_quad() : uv_sphere(), settings, renderer, options);
    if (!r) return r.errors();
    (floor ? summary.floor_pixels : summary.sphere_pixels) = r->pixels.size();
    summary.outside += r->outside_bound;
    summary.worst = std::max(summary.worst, r->worst_bound_ratio);
  }
  return summary;
}

// Returns the scene's status; prints its line.
int check_one(const std::string& path, ProbeRunner& runner, Renderer* renderer, const BuildFlags& flags) {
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
  std::optional<RenderSummary> rendered;
  if (renderer != nullptr) {
    auto summary = check_renders(*scene, *plan, *renderer, options);
    if (!summary) return failed(summary.errors());
    rendered = *summary;
  }
  const Comparison& c = result->comparison;
  // A sample passes within the stated tolerance and within its propagated
  // bound; a rendered pixel within its bound.
  const bool passed = c.passed() && result->outside_bound == 0 && (!rendered || rendered->outside == 0);
  const std::string render_text =
      rendered ? fmt::format("; rendered 64x64: sphere {} pixels, floor {} pixels, worst at {:.3g} of bound{}",
                             rendered->sphere_pixels, rendered->floor_pixels, rendered->worst,
                             rendered->outside == 0 ? "" : fmt::format(" ({} pixels outside)", rendered->outside))
               : "";
  fmt::print("{} {}: {} samples, max abs error {:.3g}, max rel error {:.3g}, worst at {:.3g} of tolerance, "
             "{:.3g} of bound{}{}\n",
             passed ? "PASS" : "FAIL", path, c.samples, c.max_abs_error, c.max_rel_error, c.worst_ratio,
             result->worst_bound_ratio,
             c.passed() && result->outside_bound == 0
                 ? ""
                 : fmt::format(" ({} out of tolerance, {} out of bound, {} not finite, worst sample {})", c.failures,
                               result->outside_bound, c.non_finite, c.worst_sample),
             render_text);
  return passed ? kSuccess : kCheckFailed;
}

int check(const CheckArguments& args) {
  auto runner = args.device.open();
  if (!runner) return fail(runner.errors());
  std::unique_ptr<Renderer> renderer;
  if (!args.no_render) {
    auto opened = args.device.open_renderer();
    if (!opened) return fail(opened.errors());
    renderer = std::move(*opened);
  }
  fmt::print("device: {}{}\n", (*runner)->device_name(),
             (*runner)->validating() ? " (under VK_LAYER_KHRONOS_validation)" : "");
  int worst = kSuccess, passed = 0;
  for (const auto& path : args.scenes) {
    const int status = check_one(path, **runner, renderer.get(), args.flags);
    report_validation_warnings(**runner);
    if (renderer) report_validation_warnings(*renderer);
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
  command->add_flag("--no-render", args->no_render,
                    "Skip the rendered check (each scene drawn 64x64 on the sphere and the floor, every pixel "
                    "against its bound)");
  args->device.add_to(*command);
  args->flags.add_to(*command);
  command->callback([args, &status] { status = check(*args); });
}

}  // namespace phongc::cli
