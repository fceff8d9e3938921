#pragma once
// The reference evaluator: the model of docs/scene-format.md, written
// straight from the formula and independently of the plan and the emitter
// (it reads the Scene, never a Plan), in a scalar type of the caller's choice.
//
// T is float, double, long double, or any type with the arithmetic and the
// math functions found by ADL (sqrt, pow, abs, frexp, ldexp, isinf, isnan):
// reference/oracle.h evaluates it at 113 bits with Boost.Multiprecision.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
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
Vec<T> sub(const Vec<T>& a, const Vec<T>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
template <class T>
T dot(const Vec<T>& a, const Vec<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// sqrt(s) for a T wider than long double, for the s in [0.25, 3] of length():
// Boost's cpp_bin_float computes its square root bit by bit (some 1.8 us at
// 113 bits, most of the oracle's time), while Newton's step y = (y + s/y)/2
// from the correctly rounded long double root doubles its ~63 correct bits,
// so one step (two where long double is double) lands within about one ulp
// of T. A T no wider than long double uses its own sqrt.
template <class T>
T square_root(const T& s) {
  using std::sqrt;
  constexpr int seed_bits = std::numeric_limits<long double>::digits - 1;
  if constexpr (std::numeric_limits<T>::digits <= seed_bits) {
    return sqrt(s);
  } else {
    if (s == T(0)) return s;
    T y = T(std::sqrt(static_cast<long double>(s)));
    for (int bits = seed_bits; bits < std::numeric_limits<T>::digits; bits *= 2) y = (y + s / y) / 2;
    return y;
  }
}

// |v|, neither overflowing nor underflowing for any finite input. The builtin
// types use std::hypot (the results the tests were written against); any other
// T scales by the power of two of its largest component first, which is exact,
// so only the sum of squares and the square root round. Like std::hypot, an
// infinite component gives +inf (even beside a NaN) and a NaN otherwise gives NaN.
template <class T>
T length(const Vec<T>& v) {
  if constexpr (std::is_floating_point_v<T>) {
    return std::hypot(v[0], v[1], v[2]);
  } else {
    using std::abs;
    using std::frexp;
    using std::isinf;
    using std::isnan;
    using std::ldexp;
    if (isinf(v[0]) || isinf(v[1]) || isinf(v[2])) return std::numeric_limits<T>::infinity();
    if (isnan(v[0]) || isnan(v[1]) || isnan(v[2])) return std::numeric_limits<T>::quiet_NaN();
    const T largest = std::max({abs(v[0]), abs(v[1]), abs(v[2])});
    if (largest == T(0)) return T(0);
    int exponent = 0;
    (void)frexp(largest, &exponent);  // largest = f 2^exponent, f in [0.5, 1).
    const T x = ldexp(v[0], -exponent), y = ldexp(v[1], -exponent), z = ldexp(v[2], -exponent);
    return ldexp(square_root(T(x * x + y * y + z * z)), exponent);  // The sum is in [0.25, 3].
  }
}

// v / l for l = |v|; the zero vector has no direction and stays zero
// (docs/scene-format.md: degenerate inputs).
template <class T>
Vec<T> divide_by_length(const Vec<T>& v, const T& l) {
  if (l == T(0)) return {T(0), T(0), T(0)};
  return {v[0] / l, v[1] / l, v[2] / l};
}
template <class T>
Vec<T> normalize(const Vec<T>& v) {
  return divide_by_length(v, length(v));
}

// x^alpha for the x = max(R.V, 0) >= 0 of the model, with 0^0 = 1 and
// 0^alpha = 0 for alpha > 0 (docs/scene-format.md). std::pow already does exactly that
// (C Annex F: pow(x, +-0) = 1 for every x, pow(+-0, y > 0) = +-0 or +0), so the
// builtin types keep it; any other T states the cases rather than trusting its
// library's pow with them.
template <class T>
T power(const T& x, const T& alpha) {
  if constexpr (std::is_floating_point_v<T>) {
    return std::pow(x, alpha);
  } else {
    using std::pow;
    if (alpha == T(0)) return T(1);
    if (x == T(0) && alpha > T(0)) return T(0);
    if (x == T(1)) return T(1);
    return pow(x, alpha);
  }
}

}  // namespace detail

// The scene's values in T, and the parts of the formula that do not depend on
// the surface point (m_a∘a, every directional light's S), computed once: the
// same operations in the same order as evaluating them per point, so the
// results do not depend on which shade() is called. Saves most of the time
// of a wide T, whose conversions and square roots are not cheap.
template <class T>
struct Prepared {
  struct Light {
    Vec<T> vector;  // S for a directional light, l_P for a point light.
    Vec<T> diffuse, specular;
  };

  explicit Prepared(const Scene& scene) {
    using namespace detail;
    const Material& m = scene.material;
    md = convert<T>(m.diffuse.value);
    ms = convert<T>(m.specular.value);
    alpha = static_cast<T>(m.shininess);
    const Vec<T> ma = convert<T>(m.ambient.value);
    Vec<T> a = convert<T>(scene.ambient);
    for (const auto& l : scene.directional_lights)
      for (int c = 0; c < 3; ++c) a[c] += static_cast<T>(l.ambient[c]);
    for (const auto& l : scene.point_lights)
      for (int c = 0; c < 3; ++c) a[c] += static_cast<T>(l.ambient[c]);
    ambient = {ma[0] * a[0], ma[1] * a[1], ma[2] * a[2]};
    camera = convert<T>(scene.camera);
    for (const auto& l : scene.directional_lights) {
      const Vec<T> d = normalize(convert<T>(l.direction));
      directional.push_back({{-d[0], -d[1], -d[2]}, convert<T>(l.diffuse), convert<T>(l.specular)});
    }
    for (const auto& l : scene.point_lights)
      point.push_back({convert<T>(l.position), convert<T>(l.diffuse), convert<T>(l.specular)});
    multiply_by_color = !m.any_rgb();
    textured = m.textured();
    if (!textured) color = convert<T>(std::get<Rgb>(m.color));
  }

  Vec<T> md, ms, ambient, camera;
  T alpha{};
  std::vector<Light> directional, point;
  bool multiply_by_color = true;  // FragColor = I∘C (all of m_a, m_d, m_s scalar), else I.
  bool textured = false;          // C is the texel, else `color`.
  Vec<T> color{};
};

// FragColor for one surface point. `texel` is C when the material colour is a
// texture; otherwise it is ignored.
template <class T>
Vec<T> shade(const Prepared<T>& p, const Vec<T>& position, const Vec<T>& normal, const Vec<T>& texel) {
  using namespace detail;
  Vec<T> I = p.ambient;
  const Vec<T> N = normalize(normal);
  const bool oriented = N[0] != T(0) || N[1] != T(0) || N[2] != T(0);
  if (oriented) {
    const Vec<T> V = normalize(sub(p.camera, position));
    // One light's m_d max(S.N,0) l_d + m_s max(R.V,0)^alpha l_s, divided by `attenuation_divisor`.
    auto add_light = [&](const Vec<T>& S, const Vec<T>& ld, const Vec<T>& ls, const T& attenuation_divisor) {
      const T SN = dot(S, N);
      const Vec<T> R{T(2) * SN * N[0] - S[0], T(2) * SN * N[1] - S[1], T(2) * SN * N[2] - S[2]};
      const T diffuse = std::max(SN, T(0));
      const T specular = power(std::max(dot(R, V), T(0)), p.alpha);  // 0^0 = 1.
      for (int c = 0; c < 3; ++c)
        I[c] += (p.md[c] * diffuse * ld[c] + p.ms[c] * specular * ls[c]) / attenuation_divisor;
    };
    for (const auto& l : p.directional) add_light(l.vector, l.diffuse, l.specular, T(1));
    for (const auto& l : p.point) {
      const Vec<T> to_light = sub(l.vector, position);
      const T r = length(to_light);
      add_light(divide_by_length(to_light, r), l.diffuse, l.specular, std::max(r * r, T(1)));  // normalize(to_light).
    }
  }
  if (p.multiply_by_color) {
    const Vec<T>& C = p.textured ? texel : p.color;
    for (int c = 0; c < 3; ++c) I[c] *= C[c];
  }
  return I;
}

template <class T>
Vec<T> shade(const Scene& scene, const Vec<T>& position, const Vec<T>& normal, const Vec<T>& texel) {
  return shade(Prepared<T>(scene), position, normal, texel);
}

// shade() for every sample, at the samples' exact float values.
template <class T>
std::vector<Vec<T>> shade_all(const Scene& scene, const std::vector<Sample>& samples) {
  const Prepared<T> prepared(scene);
  std::vector<Vec<T>> colors;
  colors.reserve(samples.size());
  auto widen = [](const std::array<float, 3>& v) {
    return Vec<T>{static_cast<T>(v[0]), static_cast<T>(v[1]), static_cast<T>(v[2])};
  };
  for (const auto& s : samples) colors.push_back(shade(prepared, widen(s.position), widen(s.normal), widen(s.color)));
  return colors;
}

}  // namespace phongc::reference
