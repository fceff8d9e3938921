#include "cli/support.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <set>

#include "common/limits.h"
#include "load/load.h"
#include "values/values.h"
#include "pipeline/choose.h"

namespace phongc::cli {

namespace {

DiagnosticsFormat diagnostics_format = DiagnosticsFormat::Text;

// The uber-shader's block must fit Vulkan's guaranteed minimum of
// maxUniformBufferRange, so a build runs on every device; the light limit
// that fits is derived from the layout itself.
std::optional<Diagnostic> uber_block_refuses(const UberLimits& limits, Precision precision) {
  auto size = [&](const UberLimits& l) { return uber_plan(l, precision).block.size; };
  if (size(limits) <= kMinMaxUniformBufferRange) return std::nullopt;
  // Blame the point lights if the block fits without them, else the
  // directional ones (which then cannot fit even alone).
  UberLimits without = limits;
  const char* flag = "point";
  std::size_t UberLimits::*count = &UberLimits::point;
  without.point = 0;
  if (size(without) > kMinMaxUniformBufferRange) {
    without = UberLimits{0, 0};
    flag = "directional";
    count = &UberLimits::directional;
  }
  UberLimits one = without;
  one.*count = 1;
  const std::size_t fits = (kMinMaxUniformBufferRange - size(without)) / (size(one) - size(without));
  return make<diag::UberLimitTooLarge>(flag, limits.*count, size(limits), fits, kMinMaxUniformBufferRange);
}

}  // namespace

void set_diagnostics_format(DiagnosticsFormat format) { diagnostics_format = format; }

void report(const std::vector<Diagnostic>& diagnostics) {
  if (diagnostics_format == DiagnosticsFormat::Text) {
    std::fputs(format(diagnostics).c_str(), stderr);
    return;
  }
  for (const auto& d : diagnostics) std::fprintf(stderr, "%s\n", format_json(d).c_str());
}

int fail(const std::vector<Diagnostic>& diagnostics) {
  report(diagnostics);
  return exit_status(diagnostics);
}

Result<Plan> plan_for(const Scene& scene, const BuildFlags& flags) {
  const Precision precision =
      parse_precision(flags.precision).value_or(scene.precision.value_or(Precision::Fp32));
  if (flags.uber) {
    if (auto refusal = uber_block_refuses(flags.uber_limits, precision)) return *refusal;
    if (auto refusal = uber_refuses(scene, flags.uber_limits)) return *refusal;
    return uber_plan(flags.uber_limits, precision);
  }
  if (scene.accuracy_goal && flags.precision.empty() && flags.power == "automatic" &&
      flags.normalize == "scaled" && flags.sum == "plain")
    return choose_plan(scene, *scene.accuracy_goal);
  using Power = AnalysisOptions::PowerForm;
  AnalysisOptions options;
  options.precision = precision;
  options.power = flags.power == "builtin" ? Power::Builtin
                  : flags.power == "chain" ? Power::Chain
                  : flags.power == "stable" ? Power::Stable
                                            : Power::Automatic;
  options.normalize = flags.normalize == "plain" ? NormalizeForm::Plain : NormalizeForm::Scaled;
  options.sum = flags.sum == "compensated" ? SumForm::Compensated : SumForm::Plain;
  return analyse(scene, options);
}

void DeviceFlags::add_to(CLI::App& command) {
  command.add_option("--device", device, "Use the first Vulkan device whose name contains this");
  command.add_flag("--validation", validation,
                   "Run under the Khronos validation layer (with synchronisation validation and best practices): "
                   "any error it reports fails the run; also PHONGC_VALIDATION=1");
}

Result<std::unique_ptr<ProbeRunner>> DeviceFlags::open() const {
  // Without the flag the environment decides (the runner reads PHONGC_VALIDATION).
  return ProbeRunner::open(device, validation ? std::optional<bool>(true) : std::nullopt);
}

Result<std::unique_ptr<Renderer>> DeviceFlags::open_renderer() const {
  return Renderer::open(device, validation ? std::optional<bool>(true) : std::nullopt);
}

namespace {

void report_warnings(const std::vector<std::string>& warnings) {
  // Once per message ID in the process: the same advice for every scene says nothing new.
  static std::set<std::string> seen;
  for (const auto& w : warnings)
    if (seen.insert(w.substr(0, w.find(':'))).second) std::fprintf(stderr, "warning: %s\n", w.c_str());
}

}  // namespace

void report_validation_warnings(ProbeRunner& runner) { report_warnings(runner.take_validation_warnings()); }
void report_validation_warnings(Renderer& renderer) { report_warnings(renderer.take_validation_warnings()); }

Result<Scene> scene_with_values(const std::string& scene_path, const std::string& values_path, bool uber) {
  auto scene = load_scene_file(scene_path);
  if (!scene || values_path.empty()) return scene;
  auto values = load_scene_file(values_path);
  if (!values) return values.errors();
  if (uber) return std::move(*values);
  return apply_values(*scene, *values);
}

CLI::Option* add_values_option(CLI::App& command, std::string& path) {
  return command.add_option("--values", path,
                            "Run-time values: a scene file whose values fill the block (the scene's own by default)");
}

CLI::Option* add_scene_argument(CLI::App& command, std::string& path) {
  return command.add_option("scene", path, "Scene file (JSON)")->required();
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
  // At most a list's limit each; the block they make is checked against
  // Vulkan's minimum maxUniformBufferRange when the plan is made.
  command.add_option("--uber-directional", uber_limits.directional, "Directional lights the uber-shader handles")
      ->check(CLI::Range(std::size_t{0}, kMaxLightsPerList))
      ->capture_default_str();
  command.add_option("--uber-point", uber_limits.point, "Point lights the uber-shader handles")
      ->check(CLI::Range(std::size_t{0}, kMaxLightsPerList))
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
