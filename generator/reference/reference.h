#pragma once
// The reference evaluator: the model of README "Lighting model", written
// straight from the formula and independently of the plan and the emitter
// (it reads the Scene, never a Plan), in a scalar type of the caller's choice.
#include <algorithm>
#include <array>
#include <cmath>
#include <variant>
#include <vector>

#include "scene/scene.h"

namespace phongc::reference {

template <class T>
using Vec = std::array<T, 3>;

namespace detail {

template <class T>
Vec<T> convert(const std::array<double, 3>& v) {
  return {static_cast<T>(v[0]), static_cast<T>(v[1]), static_cast<T>(v[2])};
}
template <class T>
Vec<T> sub(const Vec<T>& a, const Vec<T>& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
template <class T>
T dot(const Vec<T>& a, const Vec<T>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The zero vector has no direction and stays zero (README: degenerate inputs).
// std::hypot neither overflows nor underflows for any finite input.
template <class T>
Vec<T> normalize(const Vec<T>& v) {
  const T length = std::hypot(v[0], v[1], v[2]);
  if (length == T(0)) return {T(0), T(0), T(0)};
  return {v[0] / length, v[1] / length, v[2] / length};
}

}  // namespace detail

// FragColor for one surface point. `texel` is C when the material colour is a
// texture; otherwise it is ignored.
template <class T>
Vec<T> shade(const Scene& scene, const Vec<T>& position, const Vec<T>& normal, const Vec<T>& texel) {
  using namespace detail;
  const Material& m = scene.material;
  const Vec<T> ma = convert<T>(m.ambient.value), md = convert<T>(m.diffuse.value), ms = convert<T>(m.specular.value);
  const T alpha = static_cast<T>(m.shininess);

  Vec<T> a = convert<T>(scene.ambient);
  for (const auto& l : scene.directional_lights)
    for (int c = 0; c < 3; ++c) a[c] += static_cast<T>(l.ambient[c]);
  for (const auto& l : scene.point_lights)
    for (int c = 0; c < 3; ++c) a[c] += static_cast<T>(l.ambient[c]);

  Vec<T> I{ma[0] * a[0], ma[1] * a[1], ma[2] * a[2]};
  const Vec<T> N = normalize(normal);
  const bool oriented = N[0] != T(0) || N[1] != T(0) || N[2] != T(0);
  if (oriented) {
    const Vec<T> V = normalize(sub(convert<T>(scene.camera), position));
    // One light's m_d max(S.N,0) l_d + m_s max(R.V,0)^alpha l_s, divided by `attenuation_divisor`.
    auto add_light = [&](const Vec<T>& S, const std::array<double, 3>& ld, const std::array<double, 3>& ls,
                         T attenuation_divisor) {
      const T SN = dot(S, N);
      const Vec<T> R{T(2) * SN * N[0] - S[0], T(2) * SN * N[1] - S[1], T(2) * SN * N[2] - S[2]};
      const T diffuse = std::max(SN, T(0));
      // std::pow(0, 0) is 1, as the model requires.
      const T specular = std::pow(std::max(dot(R, V), T(0)), alpha);
      for (int c = 0; c < 3; ++c)
        I[c] += (md[c] * diffuse * static_cast<T>(ld[c]) + ms[c] * specular * static_cast<T>(ls[c])) /
                attenuation_divisor;
    };
    for (const auto& l : scene.directional_lights) {
      const Vec<T> d = normalize(convert<T>(l.direction));
      add_light({-d[0], -d[1], -d[2]}, l.diffuse, l.specular, T(1));
    }
    for (const auto& l : scene.point_lights) {
      const Vec<T> to_light = sub(convert<T>(l.position), position);
      const T r = std::hypot(to_light[0], to_light[1], to_light[2]);
      add_light(normalize(to_light), l.diffuse, l.specular, std::max(r * r, T(1)));
    }
  }
  if (!m.any_rgb()) {
    const Vec<T> C = m.textured() ? texel : convert<T>(std::get<Rgb>(m.color));
    for (int c = 0; c < 3; ++c) I[c] *= C[c];
  }
  return I;
}

// shade() for every sample, at the samples' exact float values.
template <class T>
std::vector<Vec<T>> shade_all(const Scene& scene, const std::vector<Sample>& samples) {
  std::vector<Vec<T>> colors;
  colors.reserve(samples.size());
  auto widen = [](const std::array<float, 3>& v) {
    return Vec<T>{static_cast<T>(v[0]), static_cast<T>(v[1]), static_cast<T>(v[2])};
  };
  for (const auto& s : samples) colors.push_back(shade<T>(scene, widen(s.position), widen(s.normal), widen(s.color)));
  return colors;
}

}  // namespace phongc::reference
