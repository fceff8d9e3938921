#include "leaves.h"

#include "scene/ambient.h"

namespace phongc::bound {
namespace {

using graph::Width;

bool representable(double x, const FloatFormat& f) {
  if (x == 0) return true;
  int exponent = 0;
  const double m = std::frexp(std::abs(x), &exponent);  // x = m 2^exponent, m in [0.5, 1).
  if (exponent - 1 < f.min_exponent || exponent - 1 > f.max_exponent) return false;
  const double scaled = std::ldexp(m, f.significand_bits);
  return scaled == std::floor(scaled);
}

// A literal as the shader holds it: `printed` (emit's text reads back as
// its float or double exactly), which the compiler rounds into the width:
// half through the float whose text is printed, so twice. Beside `model`,
// the value it stands for.
Interval held_literal(Real model, double printed, Width width) {
  const Interval x{model, std::min(model, Real(printed)), std::max(model, Real(printed))};
  if (width == Width::Binary64) return x;
  const float as_float = static_cast<float>(printed);
  const bool float_exact = static_cast<double>(as_float) == printed;
  if (width == Width::Binary32 && float_exact) return x;
  if (width == Width::Binary16 && float_exact && representable(printed, kBinary16)) return x;
  const FloatFormat& f = graph::format_of(width);
  const double u = f.u + (width == Width::Binary16 ? kBinary32.u : 0);
  return widened(x, u, u, f);
}

}  // namespace

Value literal_value(const graph::Expr& e) {
  return value_of(e.shape, e.width, held_literal(e.number, e.number, e.width));
}

Value scene_value(const graph::Expr& e, const Scene& scene, LoopLight loop) {
  using graph::Quantity;
  const graph::SceneValueRef& ref = e.scene;
  const Material& m = scene.material;
  const std::size_t light = ref.light.loop ? loop.light : ref.light.index;
  // The literal printed: a baked loop's element of this light.
  const std::array<double, 3>& printed = ref.elements.empty() ? ref.value : ref.elements.at(loop.element);
  const bool point = ref.light.kind == graph::LightRef::Kind::Point;
  auto field_of = [](const Coefficient& ambient, const Coefficient& diffuse, const Coefficient& specular,
                     graph::Field f) -> const Rgb& {
    return f == graph::Field::Ambient ? ambient.value : f == graph::Field::Diffuse ? diffuse.value : specular.value;
  };
  auto intensity = [&]() -> Rgb {
    if (ref.light.kind == graph::LightRef::Kind::None) return total_ambient(scene);
    const auto pick = [&](const auto& l) { return ref.field == graph::Field::Diffuse ? l.diffuse : l.specular; };
    return point ? pick(scene.point_lights.at(light)) : pick(scene.directional_lights.at(light));
  };
  std::array<double, 3> x{};
  const FloatFormat& f = graph::format_of(e.width);
  switch (ref.quantity) {
    case Quantity::Camera: x = scene.camera; break;
    case Quantity::LightPosition: x = scene.point_lights.at(light).position; break;
    case Quantity::LightDirection: x = scene.directional_lights.at(light).direction; break;
    case Quantity::Material: x = field_of(m.ambient, m.diffuse, m.specular, ref.field); break;
    case Quantity::Intensity: x = intensity(); break;
    case Quantity::Shininess: x = {m.shininess, m.shininess, m.shininess}; break;
    case Quantity::Color: x = m.textured() ? Rgb{1, 1, 1} : std::get<Rgb>(m.color); break;
    case Quantity::ToLight: {
      // The literal the analysis normalised in double, as the shader holds
      // it, beside the exact unit vector of the held direction.
      const Vec3& d = scene.directional_lights.at(light).direction;
      const Real length = std::hypot(Real(d[0]), Real(d[1]), Real(d[2]));
      Value out = value_of(e.shape, e.width);
      for (int i = 0; i < 3; ++i) out.c[i] = held_literal(-d[i] / length, printed[i], e.width);
      return out;
    }
    case Quantity::Folded: {
      // A product of held values folded in double and rounded once, against
      // the reference's product of the separately held factors: 4 u apart at most.
      const Rgb light_factor = ref.folds_light ? intensity() : Rgb{1, 1, 1};
      const Rgb& material = field_of(m.ambient, m.diffuse, m.specular, ref.field);
      Value out = value_of(e.shape, e.width);
      for (int i = 0; i < 3; ++i) {
        const int c = e.shape == graph::Shape::Vec3 ? i : 0;
        Real v = light_factor[c];
        if (ref.folds_material) v *= material[c];
        if (ref.folds_color) v *= std::get<Rgb>(m.color)[c];
        const Real e4 = 4 * f.u * std::abs(v);
        out.c[i] = {v, v - e4, v + e4};
      }
      return out;
    }
  }
  // Values the block holds as fp32 (the held scene's own: exact), or a literal of one.
  Value out = value_of(e.shape, e.width);
  for (int i = 0; i < 3; ++i) out.c[i] = held_literal(x[i], x[i], e.width);
  return out;
}

}  // namespace phongc::bound
