#include <fmt/format.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "analyse/plan.h"

namespace phongc {
namespace {

Rgb times(const Rgb& a, const Rgb& b) { return {a[0] * b[0], a[1] * b[1], a[2] * b[2]}; }
Rgb plus(const Rgb& a, const Rgb& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
bool is_zero(const Rgb& v) { return v[0] == 0 && v[1] == 0 && v[2] == 0; }
double largest(const Rgb& v) { return std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])}); }

std::string describe(const Rgb& v) { return fmt::format("({:.9g}, {:.9g}, {:.9g})", v[0], v[1], v[2]); }

// Collects decisions and errors while the plan is built.
class Analysis {
 public:
  explicit Analysis(const Scene& scene) : scene_(scene) {}

  Result<Plan> run() {
    plan_.scene_name = scene_.name;
    plan_.camera = scene_.camera;
    plan_.shininess = scene_.material.shininess;
    choose_color();
    fold_ambient();
    choose_specular_power();
    for (std::size_t i = 0; i < scene_.directional_lights.size(); ++i) add_directional(i);
    for (std::size_t i = 0; i < scene_.point_lights.size(); ++i) add_point(i);
    check_vector_fits("/camera", scene_.camera);
    check_total_fits();
    if (!errors_.empty()) return errors_;
    return std::move(plan_);
  }

 private:
  void decide(std::string subject, std::string action, std::string reason) {
    plan_.decisions.push_back({std::move(subject), std::move(action), std::move(reason)});
  }
  void fail(std::string pointer, std::string message) {
    errors_.push_back(Diagnostic{scene_.file, location_of(pointer), std::move(pointer), std::move(message)});
  }
  SourceLocation location_of(const std::string& pointer) const {
    auto it = scene_.locations.find(pointer);
    return it == scene_.locations.end() ? SourceLocation{} : it->second;
  }

  void choose_color() {
    const Material& m = scene_.material;
    if (m.any_rgb()) {
      plan_.color_source = ColorSource::Unused;
      decide("colour", "unused", "a material constant is RGB, so FragColor = I");
    } else if (const auto* texture = std::get_if<TextureColor>(&m.color)) {
      plan_.color_source = ColorSource::Texture;
      plan_.texture_binding = texture->binding;
      decide("colour", "sampled", fmt::format("the colour is a texture at set 0, binding {}", texture->binding));
    } else {
      plan_.color_source = ColorSource::Folded;
      decide("colour", "folded", fmt::format("the constant colour {} is multiplied into every constant",
                                             describe(std::get<Rgb>(m.color))));
    }
  }

  // C when it is folded into the constants, else 1.
  Rgb folded_color() const {
    if (plan_.color_source != ColorSource::Folded) return {1, 1, 1};
    return std::get<Rgb>(scene_.material.color);
  }

  void fold_ambient() {
    Rgb total = scene_.ambient;
    std::size_t contributing = 0;
    auto add = [&](const Rgb& light_ambient) {
      if (!is_zero(light_ambient)) ++contributing;
      total = plus(total, light_ambient);
    };
    for (const auto& light : scene_.directional_lights) add(light.ambient);
    for (const auto& light : scene_.point_lights) add(light.ambient);
    Rgb term = times(times(scene_.material.ambient.value, total), folded_color());
    if (is_zero(term)) {
      decide("ambient", "dropped",
             is_zero(scene_.material.ambient.value) ? "material ambient is 0" : "the total ambient light is 0");
      return;
    }
    check_fits("/material/ambient", term, "m_a * a");
    plan_.ambient = term;
    decide("ambient", "folded",
           fmt::format("m_a * a = {} with a = scene ambient + {} light ambient(s), one constant", describe(term),
                       contributing));
  }

  void choose_specular_power() {
    if (is_zero(scene_.material.specular.value)) {
      decide("specular", "dropped", "material specular is 0: no specular term, no pow");
      return;
    }
    if (plan_.shininess == 0) {
      plan_.specular_power = SpecularPower::One;
      decide("specular power", "constant 1", "shininess 0: max(R.V, 0)^0 = 1 (0^0 = 1), R and V are not computed");
    } else {
      plan_.specular_power = SpecularPower::Pow;
      decide("specular power", "pow", fmt::format("shininess {:.9g}", plan_.shininess));
    }
  }

  // Folds the material constant and C into a light's intensity; absent when zero.
  std::optional<Rgb> fold_term(const Coefficient& material, const Rgb& intensity, const std::string& pointer,
                               const char* what) {
    Rgb term = times(times(material.value, intensity), folded_color());
    if (is_zero(term)) return std::nullopt;
    check_fits(pointer, term, what);
    return term;
  }

  template <class Term>
  void record_light(const std::string& label, Term term, std::vector<Term>& into) {
    if (!term.diffuse && !term.specular) {
      decide(label, "dropped", "its diffuse and specular terms are 0 (its ambient is in the total ambient)");
      return;
    }
    if (!term.diffuse) decide(label, "diffuse dropped", "m_d * l_d is 0");
    if (!term.specular && !is_zero(scene_.material.specular.value))
      decide(label, "specular dropped", "m_s * l_s is 0");
    into.push_back(std::move(term));
  }

  void add_directional(std::size_t i) {
    const auto& light = scene_.directional_lights[i];
    const std::string base = fmt::format("/directional_lights/{}", i);
    DirectionalTerm term;
    term.scene_index = i;
    const double length = std::hypot(light.direction[0], light.direction[1], light.direction[2]);
    for (int c = 0; c < 3; ++c) term.to_light[c] = -light.direction[c] / length;
    term.diffuse = fold_term(scene_.material.diffuse, light.diffuse, base + "/diffuse", "m_d * l_d");
    term.specular = fold_term(scene_.material.specular, light.specular, base + "/specular", "m_s * l_s");
    record_light(fmt::format("directional light {}", i), std::move(term), plan_.directional);
  }

  void add_point(std::size_t i) {
    const auto& light = scene_.point_lights[i];
    const std::string base = fmt::format("/point_lights/{}", i);
    PointTerm term;
    term.scene_index = i;
    term.position = light.position;
    check_vector_fits(base + "/position", light.position);
    term.diffuse = fold_term(scene_.material.diffuse, light.diffuse, base + "/diffuse", "m_d * l_d");
    term.specular = fold_term(scene_.material.specular, light.specular, base + "/specular", "m_s * l_s");
    record_light(fmt::format("point light {}", i), std::move(term), plan_.point);
  }

  void check_fits(const std::string& pointer, const Rgb& value, const char* what) {
    if (largest(value) > FLT_MAX)
      fail(pointer, fmt::format("{} = {} does not fit in a 32-bit float shader constant (at most {:.9g})", what,
                                describe(value), FLT_MAX));
  }

  void check_vector_fits(const std::string& pointer, const Vec3& value) {
    if (largest(value) > FLT_MAX)
      fail(pointer, fmt::format("{} does not fit in a 32-bit float (at most {:.9g} in magnitude)", describe(value),
                                FLT_MAX));
  }

  // Every factor the constants meet in the shader (S.N, the specular power,
  // the attenuation, a texel) is at most 1, so this sum bounds every output.
  void check_total_fits() {
    Rgb bound = plan_.ambient.value_or(Rgb{0, 0, 0});
    auto add = [&](const auto& term) {
      if (term.diffuse) bound = plus(bound, *term.diffuse);
      if (term.specular) bound = plus(bound, *term.specular);
    };
    for (const auto& t : plan_.directional) add(t);
    for (const auto& t : plan_.point) add(t);
    if (largest(bound) > FLT_MAX)
      fail("", fmt::format("the lighting can reach {} here, beyond fp32's {:.9g}: lower the intensities",
                           describe(bound), FLT_MAX));
  }

  const Scene& scene_;
  Plan plan_;
  std::vector<Diagnostic> errors_;
};

}  // namespace

bool Plan::needs_view() const {
  if (specular_power == SpecularPower::One) return false;
  auto has_specular = [](const auto& term) { return term.specular.has_value(); };
  return std::any_of(directional.begin(), directional.end(), has_specular) ||
         std::any_of(point.begin(), point.end(), has_specular);
}

Result<Plan> analyse(const Scene& scene) { return Analysis(scene).run(); }

}  // namespace phongc
