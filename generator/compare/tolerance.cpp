#include "compare/tolerance.h"

#include <algorithm>
#include <cmath>

#include "common/float_format.h"
#include "scene/ambient.h"

namespace phongc {

Tolerance tolerance_for(const Scene& scene, Precision precision) {
  // B[c]: the sum of every term's constant (m_a a, m_d l_d, m_s l_s, times C),
  // an upper bound of the output since every geometric factor is in [0, 1]
  // and texels of the spread are too.
  const Material& m = scene.material;
  const bool folds_color = !m.any_rgb() && !m.textured();
  const Rgb ambient = total_ambient(scene);
  std::array<double, 3> bound{};
  for (int c = 0; c < 3; ++c) {
    double direct = 0;
    auto add = [&](const auto& light) {
      direct += m.diffuse.value[c] * light.diffuse[c] + m.specular.value[c] * light.specular[c];
    };
    std::for_each(scene.directional_lights.begin(), scene.directional_lights.end(), add);
    std::for_each(scene.point_lights.begin(), scene.point_lights.end(), add);
    bound[c] = (m.ambient.value[c] * ambient[c] + direct) * (folds_color ? std::get<Rgb>(m.color)[c] : 1.0);
  }
  // Unit vectors carry a few ulp of error, so S.N and R.V are off by at most
  // ~8 epsilon absolute; x^alpha multiplies that by alpha, and pow adds about
  // alpha times log2's error plus the few dozen ulp of exp2 the Vulkan
  // specification allows. Hence an absolute part of (8 + 4 alpha) 8 epsilon
  // of B, epsilon being the geometry's; the relative part, 128 epsilon of the
  // sums, covers the rounding of the folded constants and of the sums.
  const double alpha = m.shininess;
  const double absolute = (8 + 4 * alpha) * 8 * format_of(precision).epsilon;
  Tolerance t;
  t.relative = 128 * constants_format_of(precision).epsilon;
  for (int c = 0; c < 3; ++c) t.absolute[c] = absolute * bound[c];
  return t;
}

}  // namespace phongc
