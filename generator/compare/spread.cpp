#include "compare/spread.h"

#include <cmath>
#include <numbers>

namespace phongc {
namespace {

std::array<float, 3> to_float(const Vec3& v) {
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

// A texel colour that varies smoothly over the samples.
std::array<float, 3> texel(double t) {
  return {static_cast<float>(0.5 + 0.5 * std::sin(6 * t)), static_cast<float>(0.5 + 0.5 * std::sin(6 * t + 2)),
          static_cast<float>(0.5 + 0.5 * std::sin(6 * t + 4))};
}

}  // namespace

Vec3 fibonacci_point(std::size_t i, std::size_t count) {
  const double golden_angle = std::numbers::pi * (3 - std::sqrt(5.0));
  const double k = static_cast<double>(i);
  const double y = 1 - 2 * (k + 0.5) / static_cast<double>(count);
  const double ring = std::sqrt(1 - y * y);
  const double phi = golden_angle * k;
  return {ring * std::cos(phi), y, ring * std::sin(phi)};
}

std::vector<Sample> sample_spread(const Scene& scene) {
  constexpr int kSphere = 2048;
  constexpr int kFloorSide = 32;
  std::vector<Sample> samples;
  samples.reserve(kSphere + kFloorSide * kFloorSide + scene.point_lights.size() + 2);

  for (int i = 0; i < kSphere; ++i) {
    const Vec3 p = fibonacci_point(static_cast<std::size_t>(i), kSphere);
    // Normals of length 0.25 to 4: the shader must normalise them itself.
    const double length = std::exp2(-2 + 4 * ((i * 7) % 16) / 15.0);
    samples.push_back({to_float(p), to_float({p[0] * length, p[1] * length, p[2] * length}),
                       texel(static_cast<double>(i) / kSphere)});
  }
  for (int i = 0; i < kFloorSide; ++i) {
    for (int j = 0; j < kFloorSide; ++j) {
      const Vec3 p{-3 + 6.0 * i / (kFloorSide - 1), -1, -3 + 6.0 * j / (kFloorSide - 1)};
      samples.push_back({to_float(p), {0, 1, 0}, texel((i + j) / (2.0 * kFloorSide))});
    }
  }
  for (const auto& light : scene.point_lights) samples.push_back({to_float(light.position), {0, 1, 0}, {1, 1, 1}});
  samples.push_back({to_float(scene.camera), {0, 0, 1}, {1, 1, 1}});
  samples.push_back({{0.25f, 0.5f, 0.75f}, {0, 0, 0}, {1, 1, 1}});
  return samples;
}

}  // namespace phongc
