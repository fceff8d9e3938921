#include "mesh/framing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace phongc {
namespace {

using Vec = std::array<double, 3>;

Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec add_scaled(const Vec& a, const Vec& b, double s) { return {a[0] + b[0] * s, a[1] + b[1] * s, a[2] + b[2] * s}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
std::optional<Vec> unit(const Vec& v) {
  const double l = std::sqrt(dot(v, v));
  if (!(l > 1e-12) || !std::isfinite(l)) return std::nullopt;
  return Vec{v[0] / l, v[1] / l, v[2] / l};
}

// The vertices seen looking along `forward`: their tangents right (x) and up
// (y) of the axis, and their depths.
struct Extent {
  Vec forward, right, up;
  double low_x = HUGE_VAL, high_x = -HUGE_VAL, low_y = HUGE_VAL, high_y = -HUGE_VAL;
  double near = HUGE_VAL, far = 0;
};

std::optional<Extent> extent(const Mesh& mesh, double scale, const Vec& offset, const Vec& eye, const Vec& forward,
                             const Vec& up) {
  const auto right = unit(cross(forward, up));
  if (!right) return std::nullopt;
  Extent e{forward, *right, cross(*right, forward)};
  for (const auto& p : mesh.positions) {
    const Vec world{scale * (p[0] + offset[0]), scale * (p[1] + offset[1]), scale * (p[2] + offset[2])};
    const Vec q = sub(world, eye);
    const double depth = dot(q, forward);
    if (!(depth > 0)) return std::nullopt;
    const double x = dot(q, e.right) / depth, y = dot(q, e.up) / depth;
    e.low_x = std::min(e.low_x, x), e.high_x = std::max(e.high_x, x);
    e.low_y = std::min(e.low_y, y), e.high_y = std::max(e.high_y, y);
    e.near = std::min(e.near, depth), e.far = std::max(e.far, depth);
  }
  if (mesh.positions.empty()) return std::nullopt;
  return e;
}

}  // namespace

std::optional<Framing> frame_mesh(const Mesh& mesh, double scale, const std::array<double, 3>& offset,
                                  const std::array<double, 3>& eye, const std::array<double, 3>& target,
                                  const std::array<double, 3>& up, double aspect, double margin) {
  const auto forward = unit(sub(target, eye));
  if (!forward || !(aspect > 0)) return std::nullopt;
  auto e = extent(mesh, scale, offset, eye, *forward, up);
  // Aiming at the middle of the extent's tangents centres it only nearly (the
  // tangents do not turn with the axis linearly): a few rounds converge.
  constexpr int kRounds = 8;
  for (int round = 0; e && round < kRounds; ++round) {
    const double mid_x = (e->low_x + e->high_x) / 2, mid_y = (e->low_y + e->high_y) / 2;
    if (std::abs(mid_x) < 1e-12 && std::abs(mid_y) < 1e-12) break;
    const auto turned = unit(add_scaled(add_scaled(e->forward, e->right, mid_x), e->up, mid_y));
    if (!turned) return std::nullopt;
    e = extent(mesh, scale, offset, eye, *turned, up);
  }
  if (!e) return std::nullopt;
  const double half_x = std::max(std::abs(e->low_x), std::abs(e->high_x));
  const double half_y = std::max(std::abs(e->low_y), std::abs(e->high_y));
  const double tangent = std::max(half_y, half_x / aspect) * (1 + margin);
  const double degrees = 2 * std::atan(tangent) * 180 / std::numbers::pi;
  if (!(degrees <= kMaxFramedFovDegrees)) return std::nullopt;
  return Framing{e->forward, std::max(degrees, kMinFramedFovDegrees), e->near * 0.9, e->far * 1.1};
}

}  // namespace phongc
