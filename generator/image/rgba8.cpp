#include "image/rgba8.h"

#include <algorithm>
#include <cmath>

namespace phongc::image {

void Rgba8::set(int x, int y, std::array<std::uint8_t, 3> rgb, std::uint8_t alpha) {
  if (x < 0 || y < 0 || x >= static_cast<int>(width) || y >= static_cast<int>(height)) return;
  std::uint8_t* p = pixels.data() + (static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x)) * 4;
  p[0] = rgb[0], p[1] = rgb[1], p[2] = rgb[2], p[3] = alpha;
}

double srgb_encode(double linear) {
  if (!(linear > 0)) return 0;
  const double v = std::min(linear, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
}

std::uint8_t srgb8(double linear) { return static_cast<std::uint8_t>(std::lround(srgb_encode(linear) * 255)); }

double display_error_lsb8(const std::array<double, 3>& color, const std::array<double, 3>& reference) {
  double worst = 0;
  for (int c = 0; c < 3; ++c)
    worst = std::max(worst, 255 * std::abs(srgb_encode(color[c]) - srgb_encode(reference[c])));
  return worst;
}

}  // namespace phongc::image
