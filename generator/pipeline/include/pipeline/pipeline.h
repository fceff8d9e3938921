#pragma once
// The stages chained: what the CLI, the tests and the benchmarks call, so
// none of them wires the stages differently.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "analyse/plan.h"
#include "common/diagnostic.h"
#include "common/probe_abi.h"
#include "common/shader_stage.h"
#include "common/target_env.h"
#include "compare/compare.h"
#include "emit/interface.h"
#include "optimise/optimise.h"
#include "run/run.h"
#include "scene/scene.h"

namespace phongc {

struct BuildOptions {
  TargetEnv target_env = kDefaultTargetEnv;
  OptimisationLevel optimisation = OptimisationLevel::Performance;
};

struct BuiltShader {
  ShaderStage stage = ShaderStage::Fragment;
  std::string glsl;
  std::vector<std::uint32_t> spirv;  // Validated.
};

// emit -> compile -> optimise and validate.
Result<BuiltShader> build_shader(const Plan& plan, ShaderStage stage, const BuildOptions& options);

// The vertex and fragment shaders a renderer binds together: compiled and
// linked as one glslang program, so a mismatch between the vertex shader's
// outputs and the fragment shader's inputs fails (GlslDoesNotLink, a phongc
// bug), then each optimised and validated. Each module is the one
// build_shader gives for its stage.
struct GraphicsShaders {
  BuiltShader vertex;
  BuiltShader fragment;
};
// `variant` Capture gives the fragment shader's capture variant
// (emit/emit.h), which `phongc render` draws with; the vertex shader is the
// same either way.
Result<GraphicsShaders> build_graphics_shaders(const Plan& plan, const BuildOptions& options,
                                               FragmentVariant variant = FragmentVariant::Plain);

// What running the probe on some samples gave, next to the reference.
struct Verification {
  std::vector<std::array<double, 3>> colors;  // As run() returns them: fp32 widened exactly.
  std::vector<std::array<double, 3>> reference;
  Tolerance tolerance;
  Comparison comparison;
  // The propagated error bound of each sample and channel (bound/bound.h).
  std::vector<std::array<double, 3>> bounds;
  std::size_t outside_bound = 0;  // Samples with a channel whose error exceeds its bound.
  double worst_bound_ratio = 0;   // The largest error / bound over all samples and channels.
  double largest_bound = 0;       // The scene's bound over the samples: the largest per-sample bound.
};

// The propagated error bound of `plan` over `samples`, without running
// anything: the largest absolute bound, the largest relative one (over
// channels whose value is above 1e-3 of the largest value, below which a
// relative figure says nothing), and the 8-bit display error it allows.
struct BoundSummary {
  double max_absolute = 0;
  double max_relative = 0;
  double max_lsb8 = 0;
};
BoundSummary summarise_bound(const Scene& scene, const Plan& plan, const std::vector<Sample>& samples);

// The scene as a shader of `plan` holds it, for the oracle and the bound:
// as_held_by the plan's precision, with run-time values as the fp32 block
// holds them (its `ambient` the sum a, rounded once).
Scene held_by(const Scene& scene, const Plan& plan);

// One channel's error as a fraction of its bound: 0 when both are 0, +inf
// for an error (or a NaN) where the bound allows none.
double bound_ratio(double error, double bound);

// Builds the probe for `plan`, runs it over `samples` and compares it with
// the 113-bit oracle of `scene` evaluated at the values a shader of the
// plan's precision holds (compare/tolerance.h as_held_by), with that
// precision's tolerance. `scene` is the plan's source, or for run-time values
// the effective scene (values/values.h) that also fills the block.
Result<Verification> verify(const Scene& scene, const Plan& plan, const std::vector<Sample>& samples,
                            ProbeRunner& runner, const BuildOptions& options);

}  // namespace phongc
