#include "cli/support.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>

#include "load/load.h"
#include "pipeline/choose.h"

namespace phongc::cli {

void report(const std::vector<Diagnostic>& diagnostics) { std::fputs(format(diagnostics).c_str(), stderr); }

std::optional<Scene> load_scene_or_report(const std::string& path) {
  auto scene = load_scene_file(path);
  if (!scene) {
    report(scene.errors());
    return std::nullopt;
  }
  return std::move(*scene);
}

std::optional<Plan> plan_or_report(const Scene& scene, const BuildFlags& flags) {
  const Precision precision =
      parse_precision(flags.precision).value_or(scene.precision.value_or(Precision::Fp32));
  if (flags.uber) {
    if (auto refusal = uber_refuses(scene, flags.uber_limits)) {
      report({*refusal});
      return std::nullopt;
    }
    return uber_plan(flags.uber_limits, precision);
  }
  if (scene.accuracy_goal && flags.precision.empty() && flags.power == "automatic" &&
      flags.normalize == "scaled" && flags.sum == "plain") {
    auto chosen = choose_plan(scene, *scene.accuracy_goal);
    if (!chosen) {
      report(chosen.errors());
      return std::nullopt;
    }
    return std::move(*chosen);
  }
  using Power = AnalysisOptions::PowerForm;
  AnalysisOptions options;
  options.precision = precision;
  options.power = flags.power == "builtin" ? Power::Builtin
                  : flags.power == "chain" ? Power::Chain
                  : flags.power == "stable" ? Power::Stable
                                            : Power::Automatic;
  options.normalize = flags.normalize == "plain" ? NormalizeForm::Plain : NormalizeForm::Scaled;
  options.sum = flags.sum == "compensated" ? SumForm::Compensated : SumForm::Plain;
  auto plan = analyse(scene, options);
  if (!plan) {
    report(plan.errors());
    return std::nullopt;
  }
  return std::move(*plan);
}

CLI::Option* add_scene_argument(CLI::App& command, std::string& path) {
  return command.add_option("scene", path, "Scene file (JSON)")->required()->check(CLI::ExistingFile);
}

int status_for(const std::vector<Diagnostic>& diagnostics) {
  const bool about_input = std::any_of(diagnostics.begin(), diagnostics.end(),
                                       [](const Diagnostic& d) { return d.pointer.has_value(); });
  return about_input ? kInvalidInput : kInternalError;
}

void BuildFlags::add_to(CLI::App& command) {
  command.add_option("--target-env", target_env, "Vulkan version to compile and validate for")
      ->check(CLI::IsMember({"vulkan1.0", "vulkan1.1", "vulkan1.2", "vulkan1.3"}))
      ->capture_default_str();
  command.add_option("-O", optimisation, "Optimisation: -O (performance, default), -Os (size), -O0 (none)")
      ->expected(0, 1)
      ->default_str("performance")
      ->transform(CLI::Transformer({{"", "performance"}, {"s", "size"}, {"0", "none"}}, CLI::ignore_case))
      ->check(CLI::IsMember({"performance", "size", "none"}));
  command.add_option("--precision", precision,
                     "Arithmetic: fp32, fp16 (directions, dots and the specular power in half; sums in fp32) or "
                     "fp64; default: the scene's \"precision\", else fp32")
      ->check(CLI::IsMember({"fp16", "fp32", "fp64"}));
  command.add_option("--power", power,
                     "Specular power: automatic (0: 1, 1: linear, integer: chain, else pow), builtin (pow), chain, "
                     "stable (exp/log1p of |R - V|^2 / 2)")
      ->check(CLI::IsMember({"automatic", "builtin", "chain", "stable"}))
      ->capture_default_str();
  command.add_option("--normalize", normalize, "Normalisation: scaled (by the largest component first) or plain")
      ->check(CLI::IsMember({"scaled", "plain"}))
      ->capture_default_str();
  command.add_option("--sum", sum, "Summation over lights: plain or compensated (Kahan, precise)")
      ->check(CLI::IsMember({"plain", "compensated"}))
      ->capture_default_str();
  command.add_flag("--uber", uber,
                   "The general uber-shader instead of the scene's own: every value from the block, loops and "
                   "branches at run time");
  command.add_option("--uber-directional", uber_limits.directional, "Directional lights the uber-shader handles")
      ->capture_default_str();
  command.add_option("--uber-point", uber_limits.point, "Point lights the uber-shader handles")
      ->capture_default_str();
}

BuildOptions BuildFlags::options() const {
  BuildOptions options;
  options.target_env = parse_target_env(target_env).value_or(kDefaultTargetEnv);
  options.optimisation = optimisation == "none"   ? OptimisationLevel::None
                         : optimisation == "size" ? OptimisationLevel::Size
                                                  : OptimisationLevel::Performance;
  return options;
}

}  // namespace phongc::cli
