#pragma once
// Small scenes built in code, for stage tests that should not depend on the loader.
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

}  // namespace phongc::test
