#pragma once
// Stage 2, analyse: Scene -> Plan. The plan says which terms the shader
// computes, in which form, with which constants, and which values it reads
// from the uniform block at run time; the emitter follows it and decides
// nothing about the scene itself.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analyse/uniform_layout.h"
#include "common/diagnostic.h"
#include "common/float_format.h"
#include "common/precision.h"
#include "scene/scene.h"

namespace phongc {

// Where FragColor's factor C comes from.
enum class ColorSource {
  Unused,   // Some material constant is RGB: FragColor = I.
  Folded,   // A baked constant colour, multiplied into every constant.
  Uniform,  // A run-time constant colour: the shader multiplies I by it.
  Texture,  // Sampled; the shader multiplies I by the texel.
  Flagged,  // Uber-shader: the block's flags say which of the above applies.
};

// How max(R.V, 0)^alpha is computed.
enum class SpecularPower {
  One,      // alpha = 0: the factor is 1 everywhere (0^0 = 1); R and V are not needed.
  Linear,   // alpha = 1: max(R.V, 0) itself.
  Chain,    // Integer alpha: multiplications by repeated squaring, exact at 0.
  Pow,      // The builtin pow.
  Stable,   // exp(alpha log1p(-h)) with h = 1 - R.V = |R - V|^2 / 2: no cancellation near the highlight.
  Uniform,  // alpha from the block: 1 where alpha = 0, else pow.
};

// How vectors are normalised.
enum class NormalizeForm {
  Scaled,  // Divided by the largest component first: no underflow or overflow.
  Plain,   // v * inversesqrt(dot(v, v)): dot(v, v) over- or underflows for extreme lengths.
};

// How I sums the terms.
enum class SumForm {
  Plain,        // I += term.
  Compensated,  // Kahan summation with `precise`, so no compiler may reassociate it away.
};

// A colour term as the shader computes it: `constant` (folded at build time,
// in double) times the run-time factors named by the flags.
struct Term {
  Rgb constant{1, 1, 1};
  bool times_material = false;  // The material constant from the block.
  bool times_light = false;     // This light's intensity from the block.
};

struct BakedDirectional {
  std::size_t scene_index = 0;
  Vec3 to_light{0, 0, 1};  // S = -normalize(direction), in double.
  std::optional<Term> diffuse;
  std::optional<Term> specular;
};

struct BakedPoint {
  std::size_t scene_index = 0;
  Vec3 position{0, 0, 0};
  std::optional<Term> diffuse;
  std::optional<Term> specular;
};

// Baked lights of one kind with the same terms (diffuse, specular or both),
// where a loop was asked for: one loop over constant arrays of their values,
// so that the module holds their code once rather than once a light (docs/specialisation.md).
struct BakedLoop {
  std::vector<std::size_t> lights;  // Indices into Plan::directional or Plan::point, ascending.
};

// Lights whose values are in the block: all share one form.
struct RuntimeLights {
  std::size_t count = 0;        // Lights in the block's array (the maximum, for the uber-shader).
  bool count_in_block = false;  // Uber-shader: loop to the block's count, not to `count`.
  bool loop = false;            // A loop rather than one block of code per light.
  std::optional<Term> diffuse;
  std::optional<Term> specular;
};

// The multiplication chain returns 0 below x = 2^(-E/n), where x^n < 2^-E:
// far below each tier's resolution, and it keeps the chain out of subnormals
// (fp16: its smallest normal). The emitter writes it, the bound accounts for it.
inline double chain_cutoff_exponent(Precision precision) {
  return precision == Precision::Fp16 ? 14 : precision == Precision::Fp64 ? 1000 : 100;
}

// The squared lengths l2 = dot(v, v), in the positions' format (binary64
// for fp64, binary32 for fp16 and fp32), for which v * inversesqrt(l2) needs
// no scaling: from 4/u smallest normals (u the unit roundoff), so that
// flushing the dot's three products and two sums to zero loses under 5/4 u
// of l2, up to the largest finite value (an overflowed dot is inf, outside).
struct SquaredLengthRange {
  double low = 0;
  double high = 0;
};
inline SquaredLengthRange plain_normalize_range(Precision precision) {
  const FloatFormat& f = constants_format_of(precision);
  return {4 * f.min_normal / f.u, f.max};
}

// The uber-shader's flags for a material (uniform_layout.h kFlag*): the
// values packer writes them, the bound reads them.
inline std::uint32_t uber_flags(const Material& m) {
  const std::uint32_t color = m.any_rgb() ? 0u : m.textured() ? kFlagMultiplyByTexel : kFlagMultiplyByColor;
  return color | (m.specular.value != Rgb{0, 0, 0} ? kFlagSpecular : 0u);
}

// One decision and why, in words a user reads (`phongc explain`).
struct Decision {
  std::string subject;  // "specular", "directional light 0", ...
  std::string action;   // "dropped", "folded", ...
  std::string reason;
};

struct Plan {
  std::string scene_name;
  Precision precision = Precision::Fp32;
  ColorSource color_source = ColorSource::Unused;
  Rgb color{1, 1, 1};  // The constant colour when it is folded.
  std::uint32_t texture_binding = 0;
  std::optional<Term> ambient;  // m_a * a (* C); `times_light` means a from the block.
  bool camera_in_block = false;
  Vec3 camera{0, 0, 0};
  SpecularPower specular_power = SpecularPower::One;
  double shininess = 0;
  bool scalar = false;            // Every term is grey: I is computed as one float.
  bool specular_flagged = false;  // Uber-shader: specular terms only where the flags say so.
  NormalizeForm normalize = NormalizeForm::Scaled;
  SumForm sum = SumForm::Plain;
  // Point lights attenuated as (lit / r) / r rather than lit / r^2: where
  // an intensity is so large that a light beyond r^2's overflow (r ~ 1.8e19
  // in fp32) still contributes.
  bool stable_attenuation = false;
  // Every vector the shader normalises was proved to have a squared length
  // of 0 or inside plain_normalize_range (fp64: its inputs are fp32 values,
  // its baked positions of moderate size), so the plain form is exact to its
  // rounding there and no scaling is needed; the zero rule stays.
  bool plain_lengths_in_range = false;
  // fp16 only: the specular factor (R, x = R.V, h and the power) computed
  // in binary32 from the binary16 vectors: mixed precision by operation, for
  // the cancellation near the highlight that half precision loses most to
  // (docs/accuracy.md). The exponent stays the half the tier holds.
  bool specular_in_binary32 = false;
  std::vector<BakedDirectional> directional;
  std::vector<BakedPoint> point;
  std::vector<BakedLoop> directional_loops;  // The baked lights not in one are unrolled.
  std::vector<BakedLoop> point_loops;
  std::optional<RuntimeLights> runtime_directional;
  std::optional<RuntimeLights> runtime_point;
  UniformBlock block;  // Empty when nothing is read at run time.
  std::vector<Decision> decisions;
  // Built as asked, but suspect (pipeline/choose.h bound_warning): every
  // command prints these; -Werror refuses the plan instead.
  std::vector<Diagnostic> warnings;

  bool needs_view() const;  // Some specular term needs V.
  // v * inversesqrt(dot(v, v)) (with the zero rule), asked for or proved safe.
  bool normalizes_plainly() const { return normalize == NormalizeForm::Plain || plain_lengths_in_range; }
  // The shaders take a texel: the fragment shader samples the colour texture
  // at the uv the vertex shader passes on (Texture, and the uber-shader's
  // Flagged, whose flags may ask for it); the probe reads it from the sample.
  bool takes_texel() const { return color_source == ColorSource::Texture || color_source == ColorSource::Flagged; }
};

// Choices a user (or a benchmark) may force; the defaults are the analysis's.
struct AnalysisOptions {
  Precision precision = Precision::Fp32;
  // The specular power: Automatic picks (0: 1; alpha u >= min(128 u, 2^-17),
  // u the tier's unit roundoff (alpha >= 128 in fp32 and fp64, >= 2^-6 = 0.0156 in
  // fp16): stable; 1: linear;
  // integer: chain; else pow); Builtin always pow; Chain where shininess is an integer;
  // Stable the exp/log1p form. Shininess 0 is the constant 1 in every form.
  enum class PowerForm { Automatic, Builtin, Chain, Stable } power = PowerForm::Automatic;
  NormalizeForm normalize = NormalizeForm::Scaled;
  SumForm sum = SumForm::Plain;
  // fp16's specular factor: in binary32 where its power cancels near the
  // highlight (every power but 1 and a run-time one; Plan::specular_in_binary32), or in half throughout.
  enum class Mixed { Automatic, None } mixed = Mixed::Automatic;
  // Run-time light lists: unrolled up to kLargestUnrolledList lights, a loop beyond.
  enum class ListForm { Automatic, Unrolled, Loop } list_form = ListForm::Automatic;
  // Baked lights: unrolled (Automatic, Unrolled), or each group of two or
  // more of one kind with the same terms a loop over constant arrays (Loop).
  ListForm baked_form = ListForm::Automatic;
};

// The automatic specular power turns stable once the chain's or pow's loss
// near the highlight, alpha u, is this many of the tier's roundings u.
inline constexpr double kStableRoundoffs = 128;

// Run-time light lists up to this many lights are unrolled by default; longer
// ones loop (docs/specialisation.md has the measurements).
inline constexpr std::size_t kLargestUnrolledList = 32;

// Fails when a constant the fp32 shader needs is not representable, or when
// the lighting could overflow fp32, with the pointer of the value at fault.
Result<Plan> analyse(const Scene& scene, const AnalysisOptions& options = {});

// The most lights the uber-shader handles.
struct UberLimits {
  std::size_t directional = 8;
  std::size_t point = 32;
};

// The baseline a user would otherwise write: one shader for any scene up to
// `limits`, every value in the block, loops and branches at run time.
Plan uber_plan(const UberLimits& limits, Precision precision = Precision::Fp32);

// Whether `scene` fits the uber-shader of `limits`; the reason if not.
std::optional<Diagnostic> uber_refuses(const Scene& scene, const UberLimits& limits);

}  // namespace phongc
