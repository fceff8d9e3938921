#pragma once
#include "scene/scene.h"

namespace phongc {

// a: the scene's ambient plus every light's ambient (the model's definition,
// and what the run-time block's `ambient` holds).
inline Rgb total_ambient(const Scene& scene) {
  Rgb a = scene.ambient;
  auto add = [&](const auto& light) {
    for (int c = 0; c < 3; ++c) a[c] += light.ambient[c];
  };
  for (const auto& l : scene.directional_lights) add(l);
  for (const auto& l : scene.point_lights) add(l);
  return a;
}

}  // namespace phongc
