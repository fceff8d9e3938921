#include "pipeline/pipeline.h"

#include "compare/spread.h"
#include "compare/tolerance.h"
#include "compile/compile.h"
#include "emit/emit.h"
#include "reference/oracle.h"
#include "reference/reference.h"
#include "values/values.h"

namespace phongc {

Result<BuiltShader> build_shader(const Plan& plan, ShaderStage stage, const BuildOptions& options) {
  auto glsl = emit_glsl(plan, stage);
  if (!glsl) return glsl.errors();
  auto compiled = compile_glsl(*glsl, stage, options.target_env);
  if (!compiled) return compiled.errors();
  auto optimised = optimise_and_validate(*compiled, options.optimisation, options.target_env);
  if (!optimised) return optimised.errors();
  return BuiltShader{stage, std::move(*glsl), std::move(*optimised)};
}

namespace {

// The scene as the shader of `plan` holds it. The block's values are fp32 in
// every tier, and its `ambient` is a, summed before it is rounded: so the
// reference sees a folded into the scene's ambient and rounded once.
Scene held_by(const Scene& scene, const Plan& plan) {
  if (plan.block.empty()) return as_held_by(scene, plan.precision);
  Scene folded = scene;
  if (plan.ambient && plan.ambient->times_light) {
    folded.ambient = total_ambient(scene);
    for (auto& l : folded.directional_lights) l.ambient = {0, 0, 0};
    for (auto& l : folded.point_lights) l.ambient = {0, 0, 0};
  }
  const Scene rounded = rounded_to_float(folded);
  if (scene.runtime.scene || plan.color_source == ColorSource::Flagged) return rounded;
  Scene held = as_held_by(folded, plan.precision);
  held.ambient = rounded.ambient;
  if (plan.runtime_directional) held.directional_lights = rounded.directional_lights;
  if (plan.runtime_point) held.point_lights = rounded.point_lights;
  return held;
}

}  // namespace

Result<Verification> verify(const Scene& scene, const Plan& plan, const std::vector<Sample>& samples,
                            ProbeRunner& runner, const BuildOptions& options) {
  const auto format =
      plan.precision == Precision::Fp64 ? probe_abi::ColorFormat::Float64 : probe_abi::ColorFormat::Float32;
  auto probe = build_shader(plan, ShaderStage::Compute, options);
  if (!probe) return probe.errors();
  std::vector<std::byte> values;
  if (!plan.block.empty()) {
    auto packed = pack_values(plan.block, scene);
    if (!packed) return packed.errors();
    values = std::move(*packed);
  }
  auto colors = runner.run(probe->spirv, samples, values, format);
  if (!colors) return colors.errors();

  Verification v;
  v.colors = std::move(*colors);
  v.reference = reference::oracle_colors(held_by(scene, plan), samples);
  v.tolerance = tolerance_for(scene, plan.precision);
  v.comparison = compare(v.colors, v.reference, v.tolerance);
  return v;
}

}  // namespace phongc
