// phongc run SCENE.json --samples SAMPLES.json: runs the probe, prints JSON.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>

#include "cli/check_report.h"
#include "cli/commands.h"
#include "cli/support.h"
#include "load/load.h"

namespace phongc::cli {
namespace {

struct RunArguments {
  std::string scene;
  std::string samples;
  std::string values;
  DeviceFlags device;
  BuildFlags flags;
};

template <class Color>
nlohmann::json color_list(const std::vector<Color>& colors) {
  nlohmann::json list = nlohmann::json::array();
  // Floats are widened to double exactly; nlohmann prints the shortest text
  // that reads back as the same double, hence as the same float.
  for (const auto& c : colors) list.push_back({double(c[0]), double(c[1]), double(c[2])});
  return list;
}

int run(const RunArguments& args) {
  auto scene = scene_with_values(args.scene, args.values, args.flags.uber);
  if (!scene) return fail(scene.errors());
  auto samples = load_samples_file(args.samples);
  if (!samples) return fail(samples.errors());
  if (samples->camera) scene->camera = *samples->camera;
  auto planned = planned_for(*scene, args.flags);
  if (!planned) return fail(planned.errors());
  const Plan* plan = &planned->plan;

  auto runner = args.device.open();
  if (!runner) return fail(runner.errors());
  auto result = verify(*scene, *plan, planned->program, samples->samples, **runner, args.flags.options());
  report_validation_warnings(**runner);
  if (!result) return fail(result.errors());
  nlohmann::json out;
  out["device"] = (*runner)->device_name();
  out["precision"] = std::string(name(plan->precision));
  out["colors"] = color_list(result->colors);
  out["reference"] = color_list(result->reference);
  out["max_abs_error"] = result->comparison.max_abs_error;
  out["max_rel_error"] = result->comparison.max_rel_error;
  const DriverShaderCache& cache = (*runner)->driver_shader_cache();
  if (result->pipeline_creation)
    out["pipeline_creation"] =
        pipeline_creation_json<nlohmann::json>(pipeline_figures(*result->pipeline_creation, cache));
  out["driver_shader_cache"] = driver_shader_cache_json<nlohmann::json>(driver_cache_figures(cache));
  std::puts(out.dump().c_str());
  return kSuccess;
}

}  // namespace

void add_run_command(CLI::App& app, int& status) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* command = app.add_subcommand("run", "Run the scene's probe over samples on Vulkan; print JSON");
  add_scene_argument(*command, args->scene);
  command->add_option("--samples", args->samples, "Samples file (JSON)")->required();
  add_values_option(*command, args->values);
  args->device.add_to(*command);
  args->flags.add_to(*command);
  command->callback([args, &status] { status = run(*args); });
}

}  // namespace phongc::cli
