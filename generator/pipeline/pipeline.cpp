#include "pipeline/pipeline.h"

#include "compare/spread.h"
#include "compare/tolerance.h"
#include "compile/compile.h"
#include "emit/emit.h"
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

Result<Verification> verify(const Scene& scene, const Plan& plan, const std::vector<Sample>& samples,
                            ProbeRunner& runner, const BuildOptions& options) {
  auto probe = build_shader(plan, ShaderStage::Compute, options);
  if (!probe) return probe.errors();
  std::vector<std::byte> values;
  if (!plan.block.empty()) {
    auto packed = pack_values(plan.block, scene);
    if (!packed) return packed.errors();
    values = std::move(*packed);
  }
  auto colors = runner.run(probe->spirv, samples, values);
  if (!colors) return colors.errors();

  Verification v;
  v.colors = std::move(*colors);
  v.reference = reference::shade_all<double>(rounded_to_float(scene), samples);
  v.tolerance = fp32_tolerance(scene);
  v.comparison = compare(v.colors, v.reference, v.tolerance);
  return v;
}

}  // namespace phongc
