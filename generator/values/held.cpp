#include "values/held.h"

#include "reference/half.h"
#include "scene/ambient.h"
#include "scene/each_value.h"

namespace phongc {
namespace {

// What a run-time block holds, in every tier (analyse/uniform_layout.h: std140 floats).
constexpr const FloatFormat& kBlockFormat = kBinary32;

}  // namespace

double rounded_into(double x, const FloatFormat& format) {
  if (format.significand_bits == kBinary64.significand_bits) return x;
  if (format.significand_bits == kBinary32.significand_bits) return static_cast<double>(static_cast<float>(x));
  // binary16: straight from double, never through float, which could round twice.
  return round_to_half(x);
}

Scene rounded_into(const Scene& scene, const FloatFormat& format) {
  return with_each_value(scene, [&format](double x) { return rounded_into(x, format); });
}

Scene held_by(const Scene& scene, Precision precision) {
  Scene held = rounded_into(scene, constants_format_of(precision));
  held.material.shininess = rounded_into(held.material.shininess, format_of(precision));
  return held;
}

Scene held_by(const Scene& scene, const Plan& plan) {
  if (plan.block.empty()) return held_by(scene, plan.precision);
  Scene folded = scene;
  if (plan.ambient && plan.ambient->times_light) {
    folded.ambient = total_ambient(scene);
    for (auto& l : folded.directional_lights) l.ambient = {0, 0, 0};
    for (auto& l : folded.point_lights) l.ambient = {0, 0, 0};
  }
  const Scene in_block = rounded_into(folded, kBlockFormat);
  if (scene.runtime.scene || plan.color_source == ColorSource::Flagged) return in_block;
  Scene held = held_by(folded, plan.precision);
  held.ambient = in_block.ambient;
  if (plan.runtime_directional) held.directional_lights = in_block.directional_lights;
  if (plan.runtime_point) held.point_lights = in_block.point_lights;
  return held;
}

}  // namespace phongc
