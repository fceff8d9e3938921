// load -> analyse -> emit -> compile -> optimise and validate (every stage), as the CLI's
// planned_for chains them (without flags), no Vulkan device. A scene the
// loader and the analysis accept must give every shader: build_shader failing
// is an internal error (docs/command-line.md: exit status 3), hence a finding.
#include "analyse/plan.h"
#include "fuzz.h"
#include "load/load.h"
#include "pipeline/choose.h"
#include "pipeline/pipeline.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace phongc;
  auto scene = load_scene(fuzz::text(data, size), "fuzz.json");
  if (!fuzz::accepted(scene, "load_scene failed without a diagnostic")) return 0;
  auto plan = scene->accuracy_goal
                  ? choose_plan(*scene, *scene->accuracy_goal)
                  : analyse(*scene, AnalysisOptions{.precision = scene->precision.value_or(Precision::Fp32)});
  if (!fuzz::accepted(plan, "the analysis failed without a diagnostic")) return 0;
  for (ShaderStage stage : {ShaderStage::Fragment, ShaderStage::Vertex, ShaderStage::Compute}) {
    auto shader = build_shader(*plan, stage, BuildOptions{});
    if (!shader) fuzz::finding("build_shader failed: internal error", shader.errors());
    if (shader->spirv.empty()) fuzz::finding("build_shader gave an empty module");
  }
  return 0;
}
