#include "compare/tolerance.h"

#include <algorithm>

namespace phongc {

Tolerance fp32_tolerance(const Scene& scene) {
  // B[c]: the sum of every term's constant (m_a a, m_d l_d, m_s l_s, times C),
  // an upper bound of the output since every geometric factor is in [0, 1]
  // and texels of the spread are too.
  const Material& m = scene.material;
  const bool folds_color = !m.any_rgb() && !m.textured();
  std::array<double, 3> bound{};
  for (int c = 0; c < 3; ++c) {
    double ambient = scene.ambient[c];
    double direct = 0;
    auto add = [&](const auto& light) {
      ambient += light.ambient[c];
      direct += m.diffuse.value[c] * light.diffuse[c] + m.specular.value[c] * light.specular[c];
    };
    std::for_each(scene.directional_lights.begin(), scene.directional_lights.end(), add);
    std::for_each(scene.point_lights.begin(), scene.point_lights.end(), add);
    bound[c] = (m.ambient.value[c] * ambient + direct) * (folds_color ? std::get<Rgb>(m.color)[c] : 1.0);
  }
  // Unit vectors carry a few ulp of error, so S.N and R.V are off by at most
  // ~2^-19 absolute; x^alpha multiplies that by alpha, and pow adds
  // ~alpha * 2^-21 (log2) plus ~50 ulp (exp2). Hence an absolute part of
  // (8 + 4 alpha) * 2^-20 of B; the relative part covers the rounding of the
  // constants and of the sums (~2^-20 for a few dozen terms).
  const double alpha = m.shininess;
  const double absolute = (8 + 4 * alpha) * 0x1p-20;
  Tolerance t;
  t.relative = 0x1p-16;
  for (int c = 0; c < 3; ++c) t.absolute[c] = absolute * bound[c];
  return t;
}

}  // namespace phongc
