#include "pipeline/texture_model.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace phongc {

RenderTexture checkerboard_texture(std::uint32_t binding) {
  RenderTexture t;
  t.binding = binding;
  t.width = 8;
  t.height = 8;
  for (std::uint32_t j = 0; j < t.height; ++j)
    for (std::uint32_t i = 0; i < t.width; ++i)
      t.texels.push_back({(i + 1) / 8.0f, (j + 1) / 8.0f, (i + j) % 2 == 0 ? 1.0f : 0.25f, 1.0f});
  return t;
}

RenderTexture texture_from_rgba8(std::uint32_t width, std::uint32_t height, const std::vector<std::uint8_t>& rgba) {
  RenderTexture t;
  t.width = width;
  t.height = height;
  t.texels.reserve(std::size_t{width} * height);
  for (std::size_t i = 0; i + 3 < rgba.size() && t.texels.size() < std::size_t{width} * height; i += 4)
    t.texels.push_back({static_cast<float>(rgba[i] / 255.0), static_cast<float>(rgba[i + 1] / 255.0),
                        static_cast<float>(rgba[i + 2] / 255.0), static_cast<float>(rgba[i + 3] / 255.0)});
  return t;
}

std::vector<std::array<std::uint32_t, 2>> nearest_texels(const RenderTexture& texture, std::array<float, 2> uv,
                                                         std::uint32_t sub_texel_bits) {
  const double slack = std::ldexp(1.0, -static_cast<int>(std::min<std::uint32_t>(sub_texel_bits, 30)));
  // The candidate indices along one axis of `size` texels.
  const auto candidates = [slack](float coordinate, std::uint32_t size) {
    const double s = static_cast<double>(coordinate) * size;
    const auto clamp = [size](double i) {
      return static_cast<std::uint32_t>(std::clamp(i, 0.0, static_cast<double>(size - 1)));
    };
    std::vector<std::uint32_t> out{clamp(std::floor(s))};
    const double edge = std::round(s);
    if (std::abs(s - edge) <= slack && edge > 0 && edge < size) {
      const std::uint32_t other = clamp(edge) == out[0] ? clamp(edge - 1) : clamp(edge);
      if (other != out[0]) out.push_back(other);
    }
    return out;
  };
  std::vector<std::array<std::uint32_t, 2>> out;
  for (const std::uint32_t j : candidates(uv[1], texture.height))
    for (const std::uint32_t i : candidates(uv[0], texture.width)) out.push_back({i, j});
  return out;
}

TexelRange linear_texel_range(const RenderTexture& texture, std::array<float, 2> uv, std::uint32_t sub_texel_bits) {
  const double quantum = std::ldexp(1.0, -static_cast<int>(std::min<std::uint32_t>(sub_texel_bits, 30)));
  // Where along one axis of `size` texels the filter may sample: the ends of
  // the window, and each texel centre (an integer here) inside it.
  const auto positions = [quantum](float coordinate, std::uint32_t size) {
    const double x = static_cast<double>(coordinate) * size - 0.5;
    const double slack = quantum + size * std::ldexp(1.0, -22);
    std::vector<double> out{x - slack, x + slack};
    for (double k = std::ceil(x - slack); k < x + slack; ++k) out.push_back(k);
    return out;
  };
  const auto texel = [&texture](double i, double j) -> const std::array<float, 4>& {
    const auto clamp = [](double v, std::uint32_t size) {
      return static_cast<std::size_t>(std::clamp(v, 0.0, static_cast<double>(size - 1)));
    };
    return texture.texels[clamp(j, texture.height) * texture.width + clamp(i, texture.width)];
  };
  std::array<double, 3> low{HUGE_VAL, HUGE_VAL, HUGE_VAL}, high{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  double largest = 0;
  for (const double y : positions(uv[1], texture.height)) {
    for (const double x : positions(uv[0], texture.width)) {
      const double i = std::floor(x), j = std::floor(y), a = x - i, b = y - j;
      const auto &t00 = texel(i, j), &t10 = texel(i + 1, j), &t01 = texel(i, j + 1), &t11 = texel(i + 1, j + 1);
      for (int c = 0; c < 3; ++c) {
        const double v = (1 - b) * ((1 - a) * t00[c] + a * t10[c]) + b * ((1 - a) * t01[c] + a * t11[c]);
        low[c] = std::min(low[c], v);
        high[c] = std::max(high[c], v);
        for (const auto* t : {&t00, &t10, &t01, &t11}) largest = std::max(largest, std::abs(double{(*t)[c]}));
      }
    }
  }
  const double arithmetic = 4 * std::ldexp(largest, -24);
  TexelRange out;
  for (int c = 0; c < 3; ++c) {
    const double lo = low[c] - arithmetic, hi = high[c] + arithmetic;
    out.low[c] = static_cast<float>(lo);
    if (out.low[c] > lo) out.low[c] = std::nextafter(out.low[c], -HUGE_VALF);
    out.high[c] = static_cast<float>(hi);
    if (out.high[c] < hi) out.high[c] = std::nextafter(out.high[c], HUGE_VALF);
  }
  return out;
}

}  // namespace phongc
