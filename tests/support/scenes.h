#pragma once
// Small scenes built in code, for stage tests that should not depend on the loader.
#include <algorithm>
#include <vector>

#include "scene/scene.h"

namespace phongc::test {

inline Coefficient scalar(double v) { return {{v, v, v}, false}; }
inline Coefficient rgb(double r, double g, double b) { return {{r, g, b}, true}; }

// One directional light straight down -z onto the z = 0 plane, camera on +z.
inline Scene one_directional_light() {
  Scene s;
  s.name = "one_directional_light";
  s.ambient = {0.1, 0.1, 0.1};
  s.camera = {0, 0, 5};
  s.material.ambient = scalar(0.2);
  s.material.diffuse = scalar(0.5);
  s.material.specular = scalar(0.25);
  s.material.shininess = 2;
  s.material.color = Rgb{1, 1, 1};
  s.directional_lights.push_back({{0, 0, -1}, {0, 0, 0}, {1, 1, 1}, {2, 2, 2}});
  return s;
}

// `directional` directional and `point` point lights, each with diffuse and
// specular terms of its own, except that the point lights listed in
// `no_specular` have none: lights of one kind with the same terms, in one
// group or (with `no_specular`) two interleaved ones.
inline Scene many_lights(std::size_t directional, std::size_t point, std::vector<std::size_t> no_specular = {}) {
  Scene s = one_directional_light();
  s.name = "many_lights";
  s.material.specular = rgb(0.25, 0.3, 0.2);
  s.material.shininess = 12;
  s.directional_lights.clear();
  for (std::size_t k = 0; k < directional; ++k) {
    const double t = static_cast<double>(k);
    s.directional_lights.push_back(
        {{0.3 * t - 1, -1, -0.5 - 0.1 * t}, {0, 0, 0}, {0.1 + 0.01 * t, 0.2, 0.1}, {0.2, 0.1, 0.3}});
  }
  for (std::size_t k = 0; k < point; ++k) {
    const double t = static_cast<double>(k);
    const bool specular = std::find(no_specular.begin(), no_specular.end(), k) == no_specular.end();
    const Rgb specular_intensity = specular ? Rgb{0.2, 0.2, 0.1} : Rgb{0, 0, 0};
    s.point_lights.push_back(
        {{0.5 * t - 2, 2, 1 + 0.25 * t}, {0, 0, 0}, {0.3, 0.2 + 0.02 * t, 0.1}, specular_intensity});
  }
  return s;
}

}  // namespace phongc::test
