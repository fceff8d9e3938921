#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "analyse/plan.h"
#include "common/float_format.h"
#include "common/limits.h"

namespace phongc {
namespace {

Rgb times(const Rgb& a, const Rgb& b) { return {a[0] * b[0], a[1] * b[1], a[2] * b[2]}; }
Rgb plus(const Rgb& a, const Rgb& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
bool is_zero(const Rgb& v) { return v[0] == 0 && v[1] == 0 && v[2] == 0; }
bool is_grey(const Rgb& v) { return v[0] == v[1] && v[1] == v[2]; }
double largest(const Rgb& v) { return std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])}); }

std::string describe(const Rgb& v) { return fmt::format("({:.9g}, {:.9g}, {:.9g})", v[0], v[1], v[2]); }

// Integer shininess up to this uses a multiplication chain: at most 2 log2(n)
// multiplies, exact at 0 and more accurate than exp2(n log2 x).
constexpr double kLargestChain = 65536;

UniformBlock block_for(const Plan& plan);

// Collects decisions and errors while the plan is built.
class Analysis {
 public:
  Analysis(const Scene& scene, const AnalysisOptions& options)
      : scene_(scene),
        options_(options),
        material_at_run_time_(scene.runtime.scene),
        directional_at_run_time_(scene.runtime.scene || scene.runtime.directional),
        point_at_run_time_(scene.runtime.scene || scene.runtime.point) {}

  Result<Plan> run() {
    plan_.scene_name = scene_.name;
    plan_.precision = options_.precision;
    plan_.normalize = options_.normalize;
    plan_.sum = options_.sum;
    if (plan_.normalize == NormalizeForm::Plain)
      decide("normalisation", "plain", "v * inversesqrt(dot(v, v)), as asked: extreme lengths over- or underflow");
    if (plan_.sum == SumForm::Compensated) decide("summation", "compensated", "Kahan summation with precise, as asked");
    plan_.camera = scene_.camera;
    plan_.shininess = scene_.material.shininess;
    decide("precision", std::string(name(plan_.precision)),
           plan_.precision == Precision::Fp16
               ? "directions and dot products in float16 (the specular factor too with --mixed none); positions, "
                 "constants and sums in fp32"
           : plan_.precision == Precision::Fp64 ? "every operation and constant in double"
                                                : "every operation and constant in fp32");
    choose_color();
    choose_specular_power();
    choose_mixed_precision();
    fold_ambient();
    if (directional_at_run_time_) {
      plan_.runtime_directional = runtime_lights("directional lights", scene_.directional_lights.size());
    } else {
      for (std::size_t i = 0; i < scene_.directional_lights.size(); ++i) add_directional(i);
    }
    if (point_at_run_time_) {
      plan_.runtime_point = runtime_lights("point lights", scene_.point_lights.size());
    } else {
      for (std::size_t i = 0; i < scene_.point_lights.size(); ++i) add_point(i);
    }
    group_baked(plan_.directional, plan_.directional_loops, "directional");
    group_baked(plan_.point, plan_.point_loops, "point");
    choose_attenuation();
    prove_plain_lengths();
    if (!material_at_run_time_) check_vector_fits("/camera", scene_.camera);
    plan_.camera_in_block = material_at_run_time_ && plan_.needs_view();
    choose_scalar_arithmetic();
    if (!scene_.runtime.any()) check_total_fits();
    plan_.block = block_for(plan_);
    if (!errors_.empty()) return errors_;
    return std::move(plan_);
  }

 private:
  void decide(std::string subject, std::string action, std::string reason) {
    plan_.decisions.push_back({std::move(subject), std::move(action), std::move(reason)});
  }
  void fail(std::string pointer, Diagnostic d) { errors_.push_back(scene_.located(std::move(d), std::move(pointer))); }

  // Whether a material term exists: with baked values, when it is not zero;
  // with run-time values, when the scene has the key (0 may change later).
  bool has(const Coefficient& c) const { return material_at_run_time_ ? c.given : !is_zero(c.value); }

  void choose_color() {
    const Material& m = scene_.material;
    if (m.any_rgb()) {
      plan_.color_source = ColorSource::Unused;
      decide("colour", "unused", "a material constant is RGB, so FragColor = I");
    } else if (const auto* texture = std::get_if<TextureColor>(&m.color)) {
      plan_.color_source = ColorSource::Texture;
      plan_.texture_binding = texture->binding;
      decide("colour", "sampled", fmt::format("the colour is a texture at set 0, binding {}", texture->binding));
    } else if (material_at_run_time_) {
      plan_.color_source = ColorSource::Uniform;
      decide("colour", "run time", "the colour is read from the block and multiplies I");
    } else {
      plan_.color_source = ColorSource::Folded;
      plan_.color = std::get<Rgb>(m.color);
      decide("colour", "folded",
             fmt::format("the constant colour {} is multiplied into every constant", describe(plan_.color)));
    }
  }

  // C when it is folded into the constants, else 1.
  Rgb folded_color() const { return plan_.color_source == ColorSource::Folded ? plan_.color : Rgb{1, 1, 1}; }

  double unit_roundoff() const { return format_of(plan_.precision).u; }

  // x = R.V near 1 carries about one rounding u of absolute error, and x^alpha
  // multiplies its relative error by alpha: the chain or pow loses about
  // alpha u near the highlight (docs/accuracy.md, "Sharp highlights", has the
  // measurement), where h = |R - V|^2 / 2 = 1 - R.V has no such cancellation. The
  // loss is large once it is kStableRoundoffs of the tier's own roundings
  // (alpha >= 128 in every tier: the rest of the shader costs tens of u), or
  // once it reaches 2^-17 absolute (fp16: any alpha from 2^-6 = 0.0156, where the
  // tier's 2^-11 leaves no margin at all).
  bool cancellation_is_large(double alpha) const {
    const double loss = alpha * unit_roundoff();
    return loss >= std::min(kStableRoundoffs * unit_roundoff(), 0x1p-17);
  }

  void choose_specular_power() {
    const double alpha = plan_.shininess;
    // fp16 computes the power in half: the exponent itself must be a half.
    if (plan_.precision == Precision::Fp16 && has(scene_.material.specular) && alpha > kBinary16.max)
      fail("/material/shininess", make<diag::ShininessTooLarge>(fmt::format("{:.9g}", alpha), "fp16", kBinary16.max));
    if (!has(scene_.material.specular)) {
      decide("specular", "dropped",
             material_at_run_time_ ? "the material has no specular key: no specular term, no pow"
                                   : "material specular is 0: no specular term, no pow");
    } else if (material_at_run_time_) {
      plan_.specular_power = SpecularPower::Uniform;
      decide("specular power", "pow at run time",
             "shininess is read from the block; where it is 0 the factor is 1 (0^0 = 1), never pow(0, 0)");
    } else if (alpha == 0) {
      plan_.specular_power = SpecularPower::One;
      decide("specular power", "constant 1", "shininess 0: max(R.V, 0)^0 = 1 (0^0 = 1), R and V are not computed");
    } else if (options_.power == AnalysisOptions::PowerForm::Builtin) {
      plan_.specular_power = SpecularPower::Pow;
      decide("specular power", "pow", fmt::format("shininess {:.9g}: the builtin pow was asked for", alpha));
    } else if (options_.power == AnalysisOptions::PowerForm::Stable) {
      plan_.specular_power = SpecularPower::Stable;
      decide("specular power", "exp/log1p",
             fmt::format("shininess {:.9g}: exp(alpha log1p(-h)) with 1 - R.V = |R - V|^2 / 2, as asked", alpha));
    } else if (options_.power == AnalysisOptions::PowerForm::Automatic && cancellation_is_large(alpha)) {
      plan_.specular_power = SpecularPower::Stable;
      decide("specular power", "exp/log1p",
             fmt::format("shininess {:.9g} is large for {}: 1 - R.V would cancel near the highlight (relative error "
                         "~{:.2g}), so exp(alpha log1p(-h)) with h = |R - V|^2 / 2",
                         alpha, name(plan_.precision), alpha * unit_roundoff()));
    } else if (alpha == 1 && options_.power == AnalysisOptions::PowerForm::Automatic) {
      plan_.specular_power = SpecularPower::Linear;
      decide("specular power", "no pow", "shininess 1: the factor is max(R.V, 0) itself");
    } else if (alpha == std::floor(alpha) && alpha <= kLargestChain) {
      plan_.specular_power = SpecularPower::Chain;
      decide("specular power", "multiplication chain",
             fmt::format("shininess {:.9g} is an integer: pow replaced by repeated squaring", alpha));
    } else {
      plan_.specular_power = SpecularPower::Pow;
      decide("specular power", "pow",
             fmt::format("shininess {:.9g} is not an integer up to {:.9g}", alpha, kLargestChain));
    }
  }

  // fp16's largest loss is the specular factor's: R.V near 1, raised to
  // alpha. Its operations in binary32 (from the half vectors, which keep
  // their own roundings) bound it 1.5-1.7x tighter at shininess 128-1000;
  // a run-time shininess stays in half, as the tier holds it.
  void choose_mixed_precision() {
    const SpecularPower p = plan_.specular_power;
    if (plan_.precision != Precision::Fp16 || options_.mixed == AnalysisOptions::Mixed::None) return;
    if (p == SpecularPower::One || p == SpecularPower::Linear || p == SpecularPower::Uniform) return;
    plan_.specular_in_binary32 = true;
    decide("specular factor", "in fp32",
           fmt::format("fp16 with shininess {:.9g}: R, R.V and the power in fp32 from the half vectors, where "
                       "R.V's cancellation near the highlight costs half precision most",
                       plan_.shininess));
  }

  void fold_ambient() {
    const Coefficient& ma = scene_.material.ambient;
    if (!has(ma)) {
      decide("ambient", "dropped", material_at_run_time_ ? "the material has no ambient key" : "material ambient is 0");
      return;
    }
    if (scene_.runtime.any()) {
      // a sums the scene's and every light's ambient, some of them run-time values.
      Term term{material_at_run_time_ ? Rgb{1, 1, 1} : times(ma.value, folded_color()), material_at_run_time_, true};
      if (!material_at_run_time_) check_fits("/material/ambient", term.constant, "m_a (* C)");
      plan_.ambient = term;
      decide("ambient", "run time", "a = scene ambient + every light's ambient is read from the block");
      return;
    }
    Rgb total = scene_.ambient;
    std::size_t contributing = 0;
    auto add = [&](const Rgb& light_ambient) {
      if (!is_zero(light_ambient)) ++contributing;
      total = plus(total, light_ambient);
    };
    for (const auto& light : scene_.directional_lights) add(light.ambient);
    for (const auto& light : scene_.point_lights) add(light.ambient);
    Rgb constant = times(times(ma.value, total), folded_color());
    if (is_zero(constant)) {
      decide("ambient", "dropped", "the total ambient light is 0");
      return;
    }
    check_fits("/material/ambient", constant, "m_a * a");
    plan_.ambient = Term{constant, false, false};
    decide("ambient", "folded",
           fmt::format("m_a * a = {} with a = scene ambient + {} light ambient(s), one constant", describe(constant),
                       contributing));
  }

  bool has_specular_term() const { return has(scene_.material.specular); }

  // A term of a light whose intensity is baked; absent when zero.
  std::optional<Term> baked_term(const Coefficient& material, const Rgb& intensity, const std::string& pointer,
                                 const char* what) {
    Rgb constant = times(times(material.value, intensity), folded_color());
    if (is_zero(constant)) return std::nullopt;
    check_fits(pointer, constant, what);
    return Term{constant, false, false};
  }

  template <class Light>
  void record_light(const std::string& label, Light light, std::vector<Light>& into) {
    if (!light.diffuse && !light.specular) {
      decide(label, "dropped", "its diffuse and specular terms are 0 (its ambient is in the total ambient)");
      return;
    }
    if (!light.diffuse) decide(label, "diffuse dropped", "m_d * l_d is 0");
    if (!light.specular && has_specular_term()) decide(label, "specular dropped", "m_s * l_s is 0");
    into.push_back(std::move(light));
  }

  void add_directional(std::size_t i) {
    const auto& light = scene_.directional_lights[i];
    const std::string base = fmt::format("/directional_lights/{}", i);
    BakedDirectional baked;
    baked.scene_index = i;
    const double length = std::hypot(light.direction[0], light.direction[1], light.direction[2]);
    for (int c = 0; c < 3; ++c) baked.to_light[c] = -light.direction[c] / length;
    baked.diffuse = baked_term(scene_.material.diffuse, light.diffuse, base + "/diffuse", "m_d * l_d");
    if (has_specular_term())
      baked.specular = baked_term(scene_.material.specular, light.specular, base + "/specular", "m_s * l_s");
    record_light(fmt::format("directional light {}", i), std::move(baked), plan_.directional);
  }

  void add_point(std::size_t i) {
    const auto& light = scene_.point_lights[i];
    const std::string base = fmt::format("/point_lights/{}", i);
    BakedPoint baked;
    baked.scene_index = i;
    baked.position = light.position;
    check_vector_fits(base + "/position", light.position);
    baked.diffuse = baked_term(scene_.material.diffuse, light.diffuse, base + "/diffuse", "m_d * l_d");
    if (has_specular_term())
      baked.specular = baked_term(scene_.material.specular, light.specular, base + "/specular", "m_s * l_s");
    record_light(fmt::format("point light {}", i), std::move(baked), plan_.point);
  }

  // A run-time term: the material constant (baked, times C, or from the
  // block) times the light's intensity from the block.
  std::optional<Term> runtime_term(const Coefficient& material) const {
    if (!has(material)) return std::nullopt;
    if (material_at_run_time_) return Term{{1, 1, 1}, true, true};
    return Term{times(material.value, folded_color()), false, true};
  }

  std::optional<RuntimeLights> runtime_lights(const std::string& label, std::size_t count) {
    if (count == 0) return std::nullopt;
    RuntimeLights lights;
    lights.count = count;
    lights.diffuse = runtime_term(scene_.material.diffuse);
    lights.specular = runtime_term(scene_.material.specular);
    if (!lights.diffuse && !lights.specular) {
      decide(label, "dropped", "the material has no diffuse or specular term");
      return std::nullopt;
    }
    using Form = AnalysisOptions::ListForm;
    lights.loop =
        options_.list_form == Form::Automatic ? count > kLargestUnrolledList : options_.list_form == Form::Loop;
    decide(label, lights.loop ? "loop" : "unrolled",
           options_.list_form == Form::Automatic
               ? fmt::format("{} light(s) with values read from the block; lists longer than {} loop", count,
                             kLargestUnrolledList)
               : fmt::format("{} light(s) with values read from the block; the form was asked for", count));
    return lights;
  }

  // Baked lights are unrolled: each light's values are literals in code of
  // its own. Asked for (--lights loop), the lights of one kind with the same
  // terms loop over constant arrays instead: a module a fraction of the
  // size, built faster, whose code the driver compiles once, if it does not
  // unroll the loop itself (docs/specialisation.md: lavapipe unrolls it
  // up to 32 lights and compiles it far slower beyond).
  // The lights' scene indices, runs of consecutive ones as ranges: "0, 2-4".
  template <class Light>
  static std::string scene_indices(const std::vector<Light>& lights, const std::vector<std::size_t>& members) {
    std::vector<std::string> parts;
    for (std::size_t k = 0; k < members.size();) {
      std::size_t end = k;
      while (end + 1 < members.size() && lights[members[end + 1]].scene_index == lights[members[end]].scene_index + 1)
        ++end;
      const std::size_t first = lights[members[k]].scene_index, last = lights[members[end]].scene_index;
      parts.push_back(first == last ? fmt::format("{}", first) : fmt::format("{}-{}", first, last));
      k = end + 1;
    }
    return fmt::format("{}", fmt::join(parts, ", "));
  }

  template <class Light>
  void group_baked(const std::vector<Light>& lights, std::vector<BakedLoop>& loops, const char* noun) {
    const std::pair<bool, bool> shapes[] = {{true, true}, {true, false}, {false, true}};
    bool could_loop = false;
    for (auto [diffuse, specular] : shapes) {
      BakedLoop loop;
      for (std::size_t k = 0; k < lights.size(); ++k)
        if (lights[k].diffuse.has_value() == diffuse && lights[k].specular.has_value() == specular)
          loop.lights.push_back(k);
      if (loop.lights.size() < 2) continue;
      could_loop = true;
      if (options_.baked_form != AnalysisOptions::ListForm::Loop) continue;
      decide(fmt::format("{} lights {} ({})", noun, scene_indices(lights, loop.lights),
                         diffuse && specular ? "diffuse and specular"
                         : diffuse           ? "diffuse only"
                                             : "specular only"),
             "loop over constant arrays",
             fmt::format("asked for: one copy of their code, the {} lights' values in arrays", loop.lights.size()));
      loops.push_back(std::move(loop));
    }
    if (could_loop && loops.empty())
      decide(fmt::format("{} lights", noun), "unrolled",
             "each light's values are literals in code of its own (--lights loop: one loop over constant arrays)");
  }

  // Beyond r = sqrt(max) r^2 overflows and the light contributes 0; that is
  // wrong by at most K / max for a term constant K, which matters only when K
  // is within 2^30 of the format's largest value (or unknown: run-time values).
  void choose_attenuation() {
    if (plan_.point.empty() && !plan_.runtime_point) return;
    const double largest_finite = constants_format_of(plan_.precision).max;
    double largest_term = 0;
    for (const auto& l : plan_.point)
      for (const auto* t : {&l.diffuse, &l.specular})
        if (*t) largest_term = std::max(largest_term, largest((*t)->constant));
    const bool hazard =
        plan_.runtime_point.has_value() ? plan_.precision != Precision::Fp64 : largest_term * 0x1p30 > largest_finite;
    if (!hazard) return;
    plan_.stable_attenuation = true;
    decide("attenuation", "(lit / r) / r",
           plan_.runtime_point ? "run-time intensities may be large: r^2 must not overflow"
                               : fmt::format("a point light's term reaches {:.3g}: beyond r ~ 1.8e19, r^2 overflows "
                                             "while the light still contributes",
                                             largest_term));
  }

  // fp64 normalises vectors whose components are fp32 values (normals,
  // run-time values) or differences of one and a baked double: a nonzero
  // component is then at least the gap from the double to the nearest other
  // fp32 value (2^-149 from one that is a float), and at most its magnitude
  // plus fp32's largest. When every such square lies well inside
  // plain_normalize_range, l2 = dot(v, v) is 0 or in range: no scaling needed.
  // fp16 and fp32 compute in the inputs' own format, whose squares over- and
  // underflow.
  void prove_plain_lengths() {
    if (plan_.precision != Precision::Fp64) return;
    const SquaredLengthRange range = plain_normalize_range(plan_.precision);
    const double largest_float = kBinary32.max;
    auto in_range = [&](const Vec3& baked) {
      for (double c : baked) {
        const auto f = static_cast<float>(c);  // Nearest, or +-inf beyond fp32's range.
        double gap = kBinary32.min_subnormal;
        if (static_cast<double>(f) != c) {
          const float other = static_cast<double>(f) < c ? std::nextafter(f, HUGE_VALF) : std::nextafter(f, -HUGE_VALF);
          gap = std::min(std::abs(c - static_cast<double>(f)), std::abs(c - static_cast<double>(other)));
        }
        const double largest = std::abs(c) + largest_float;
        // Margins of 2 for the dot's rounding, far more than its 3 u.
        if (gap * gap < 2 * range.low || 3 * largest * largest > range.high / 2) return false;
      }
      return true;
    };
    const Vec3 origin{0, 0, 0};  // A normal, or a difference of fp32 values.
    bool proved = in_range(origin);
    if (plan_.needs_view() && !material_at_run_time_) proved = proved && in_range(scene_.camera);
    for (const auto& l : plan_.point) proved = proved && in_range(l.position);
    if (!proved) return;
    plan_.plain_lengths_in_range = true;
    decide("normalisation", "plain, proved safe",
           "every normalised vector has fp32 components or baked ones of moderate size: dot(v, v) in double is 0 or "
           "inside its normal range, so v * inversesqrt(dot(v, v)) needs no scaling");
  }

  // One float instead of a vec3 when every term is grey and nothing is
  // per-channel at run time.
  void choose_scalar_arithmetic() {
    if (scene_.runtime.any()) return;
    auto grey = [](const std::optional<Term>& t) { return !t || is_grey(t->constant); };
    bool all_grey = grey(plan_.ambient);
    for (const auto& l : plan_.directional) all_grey = all_grey && grey(l.diffuse) && grey(l.specular);
    for (const auto& l : plan_.point) all_grey = all_grey && grey(l.diffuse) && grey(l.specular);
    if (!all_grey) return;
    plan_.scalar = true;
    decide("arithmetic", "scalar", "every constant is grey: I is one float, widened to RGB once");
  }

  // fp16 keeps its constants and sums in fp32 (docs/accuracy.md), so
  // fp32's limit applies to both; fp64 holds any scene value.
  bool constants_in_fp32() const { return plan_.precision != Precision::Fp64; }

  void check_fits(const std::string& pointer, const Rgb& value, const char* what) {
    if (constants_in_fp32() && largest(value) > kBinary32.max)
      fail(pointer, make<diag::ConstantOverflow>(what, describe(value), kBinary32.max));
  }

  void check_vector_fits(const std::string& pointer, const Vec3& value) {
    if (constants_in_fp32() && largest(value) > kBinary32.max)
      fail(pointer, make<diag::VectorOverflow>(describe(value), kBinary32.max));
  }

  // Every factor the constants meet in the shader (S.N, the specular power,
  // the attenuation, a texel) is at most 1, so this sum bounds every output.
  void check_total_fits() {
    Rgb bound = plan_.ambient ? plan_.ambient->constant : Rgb{0, 0, 0};
    auto add = [&](const auto& light) {
      if (light.diffuse) bound = plus(bound, light.diffuse->constant);
      if (light.specular) bound = plus(bound, light.specular->constant);
    };
    std::for_each(plan_.directional.begin(), plan_.directional.end(), add);
    std::for_each(plan_.point.begin(), plan_.point.end(), add);
    if (constants_in_fp32() && largest(bound) > kBinary32.max)
      fail("", make<diag::LightingOverflow>(describe(bound), kBinary32.max));
  }

  const Scene& scene_;
  const AnalysisOptions options_;
  const bool material_at_run_time_;
  const bool directional_at_run_time_;
  const bool point_at_run_time_;
  Plan plan_;
  std::vector<Diagnostic> errors_;
};

// The block holds exactly what the plan reads at run time, in a fixed order:
// the 4-byte scalars first, so they share one 16-byte slot.
UniformBlock block_for(const Plan& plan) {
  UniformLayoutBuilder b;
  const auto* dir = plan.runtime_directional ? &*plan.runtime_directional : nullptr;
  const auto* point = plan.runtime_point ? &*plan.runtime_point : nullptr;
  if (dir && dir->count_in_block) b.scalar(UniformValue::DirectionalCount, "directional_count", "uint");
  if (point && point->count_in_block) b.scalar(UniformValue::PointCount, "point_count", "uint");
  if (plan.specular_power == SpecularPower::Uniform) b.scalar(UniformValue::Shininess, "shininess", "float");
  if (plan.color_source == ColorSource::Flagged) b.scalar(UniformValue::Flags, "flags", "uint");
  if (plan.ambient && plan.ambient->times_light) b.vec4(UniformValue::Ambient, "ambient");
  if (plan.camera_in_block) b.vec4(UniformValue::Camera, "camera");
  if (plan.ambient && plan.ambient->times_material) b.vec4(UniformValue::MaterialAmbient, "material_ambient");
  bool diffuse = false, specular = false;
  for (const auto* lights : {dir, point}) {
    if (lights && lights->diffuse && lights->diffuse->times_material) diffuse = true;
    if (lights && lights->specular && lights->specular->times_material) specular = true;
  }
  if (diffuse) b.vec4(UniformValue::MaterialDiffuse, "material_diffuse");
  if (specular) b.vec4(UniformValue::MaterialSpecular, "material_specular");
  if (plan.color_source == ColorSource::Uniform || plan.color_source == ColorSource::Flagged)
    b.vec4(UniformValue::MaterialColor, "material_color");
  auto fields = [](const RuntimeLights& lights, UniformValue where, const char* where_name) {
    std::vector<std::pair<UniformValue, std::string>> f{{where, where_name}};
    if (lights.diffuse) f.emplace_back(UniformValue::LightDiffuse, "diffuse");
    if (lights.specular) f.emplace_back(UniformValue::LightSpecular, "specular");
    return f;
  };
  if (dir)
    b.struct_array(UniformValue::DirectionalLights, "directional", "PhongcDirectionalLight",
                   static_cast<std::uint32_t>(dir->count), fields(*dir, UniformValue::LightDirection, "direction"));
  if (point)
    b.struct_array(UniformValue::PointLights, "point", "PhongcPointLight", static_cast<std::uint32_t>(point->count),
                   fields(*point, UniformValue::LightPosition, "position"));
  return b.finish();
}

}  // namespace

bool Plan::needs_view() const {
  if (specular_power == SpecularPower::One) return false;
  auto has_specular = [](const auto& light) { return light.specular.has_value(); };
  return std::any_of(directional.begin(), directional.end(), has_specular) ||
         std::any_of(point.begin(), point.end(), has_specular) ||
         (runtime_directional && runtime_directional->specular) || (runtime_point && runtime_point->specular);
}

Result<Plan> analyse(const Scene& scene, const AnalysisOptions& options) { return Analysis(scene, options).run(); }

Plan uber_plan(const UberLimits& limits, Precision precision) {
  Plan plan;
  plan.scene_name = "uber";
  plan.precision = precision;
  plan.color_source = ColorSource::Flagged;
  plan.texture_binding = 1;
  const Term from_block{{1, 1, 1}, true, true};
  plan.ambient = from_block;
  plan.specular_power = SpecularPower::Uniform;
  plan.camera_in_block = true;
  plan.specular_flagged = true;
  // Any values: r^2 must not overflow (as the run-time plans decide).
  plan.stable_attenuation = precision != Precision::Fp64;
  // fp64 normalises only fp32 values from the block and the samples (prove_plain_lengths).
  plan.plain_lengths_in_range = precision == Precision::Fp64;
  for (auto [lights, count] :
       {std::pair{&plan.runtime_directional, limits.directional}, std::pair{&plan.runtime_point, limits.point}}) {
    *lights = RuntimeLights{count, true, true, from_block, from_block};
  }
  plan.block = block_for(plan);
  plan.decisions.push_back({"precision", std::string(name(precision)), "asked for"});
  plan.decisions.push_back({"uber-shader", "general",
                            fmt::format("every value from the block, up to {} directional and {} point lights, "
                                        "loops and branches at run time",
                                        limits.directional, limits.point)});
  return plan;
}

std::optional<Diagnostic> uber_refuses(const Scene& scene, const UberLimits& limits) {
  auto refuse = [&](const char* pointer, std::size_t count, std::size_t limit, const char* what, const char* flag) {
    return scene.located(make<diag::UberTooSmall>(count, what, limit, limit, flag), pointer);
  };
  if (scene.directional_lights.size() > limits.directional)
    return refuse("/directional_lights", scene.directional_lights.size(), limits.directional, "directional lights",
                  "directional");
  if (scene.point_lights.size() > limits.point)
    return refuse("/point_lights", scene.point_lights.size(), limits.point, "point lights", "point");
  return std::nullopt;
}

}  // namespace phongc
