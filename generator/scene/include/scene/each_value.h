#pragma once
// The scene with `f` applied to every number it holds: how a scene is
// rounded to the format a shader tier keeps its constants in.
#include <utility>
#include <variant>

#include "scene/scene.h"

namespace phongc {

template <class F>
Scene with_each_value(const Scene& scene, F&& f) {
  Scene s = scene;
  auto each = [&f](std::array<double, 3>& v) {
    for (double& x : v) x = f(x);
  };
  each(s.ambient);
  each(s.camera);
  each(s.material.ambient.value);
  each(s.material.diffuse.value);
  each(s.material.specular.value);
  s.material.shininess = f(s.material.shininess);
  if (auto* c = std::get_if<Rgb>(&s.material.color)) each(*c);
  for (auto& l : s.directional_lights) {
    for (auto* v : {&l.direction, &l.ambient, &l.diffuse, &l.specular}) each(*v);
  }
  for (auto& l : s.point_lights) {
    for (auto* v : {&l.position, &l.ambient, &l.diffuse, &l.specular}) each(*v);
  }
  return s;
}

}  // namespace phongc
