#pragma once
// What both benchmark programs need: the timed samples and small statistics.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "scene/scene.h"

namespace phongc::bench {

// A Fibonacci sphere of `count` points around radius 1 (the radius jittered by
// a formula of the index, no RNG), normals outward of length 0.5 to 2 so the
// shader normalises them itself, texel colours varying for textured scenes.
inline std::vector<Sample> timing_samples(std::size_t count) {
  std::vector<Sample> samples(count);
  const double golden_angle = std::numbers::pi * (3 - std::sqrt(5.0));
  for (std::size_t i = 0; i < count; ++i) {
    const double y = 1 - 2 * (static_cast<double>(i) + 0.5) / static_cast<double>(count);
    const double ring = std::sqrt(std::max(0.0, 1 - y * y));
    const double phi = golden_angle * static_cast<double>(i);
    const double radius = 1 + 0.1 * (static_cast<double>((i * 37) % 11) / 10.0 - 0.5);
    const double length = std::exp2(-1 + 2 * static_cast<double>((i * 7) % 16) / 15.0);
    const double u[3] = {ring * std::cos(phi), y, ring * std::sin(phi)};
    for (int c = 0; c < 3; ++c) {
      samples[i].position[c] = static_cast<float>(radius * u[c]);
      samples[i].normal[c] = static_cast<float>(length * u[c]);
      samples[i].color[c] = static_cast<float>(0.5 + 0.5 * std::sin(phi + 2 * c));
    }
  }
  return samples;
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : (v[m - 1] + v[m]) / 2;
}

inline std::string first_line(const std::vector<Diagnostic>& errors) {
  std::string text = format(errors);
  if (auto nl = text.find('\n'); nl != std::string::npos) text.resize(nl);
  return text;
}

}  // namespace phongc::bench
