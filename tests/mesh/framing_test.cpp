// Framing a mesh from a camera that stays put (render --fov auto): the look
// direction centres the mesh, the field of view fills the picture with the
// margin to spare, and a camera too close is refused rather than distorted.
#include "mesh/framing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace phongc {
namespace {

using Vec = std::array<double, 3>;

// The tangents of `mesh`'s vertices seen from `eye` along f.forward, with
// +y up, as fractions of the frame's half-width and half-height.
struct Seen {
  double low_x = HUGE_VAL, high_x = -HUGE_VAL, low_y = HUGE_VAL, high_y = -HUGE_VAL;
};
Seen seen(const Mesh& mesh, double scale, const Vec& offset, const Vec& eye, const Framing& f, double aspect) {
  const Vec& d = f.forward;
  Vec right{d[1] * 0 - d[2] * 1, d[2] * 0 - d[0] * 0, d[0] * 1 - d[1] * 0};  // d x (0, 1, 0)
  const double rl = std::hypot(right[0], right[1], right[2]);
  for (double& c : right) c /= rl;
  const Vec up{right[1] * d[2] - right[2] * d[1], right[2] * d[0] - right[0] * d[2], right[0] * d[1] - right[1] * d[0]};
  const double half_y = std::tan(f.vertical_fov_degrees * std::numbers::pi / 360), half_x = half_y * aspect;
  Seen s;
  for (const auto& p : mesh.positions) {
    const Vec q{scale * (p[0] + offset[0]) - eye[0], scale * (p[1] + offset[1]) - eye[1],
                scale * (p[2] + offset[2]) - eye[2]};
    const double depth = q[0] * d[0] + q[1] * d[1] + q[2] * d[2];
    const double x = (q[0] * right[0] + q[1] * right[1] + q[2] * right[2]) / depth / half_x;
    const double y = (q[0] * up[0] + q[1] * up[1] + q[2] * up[2]) / depth / half_y;
    s.low_x = std::min(s.low_x, x), s.high_x = std::max(s.high_x, x);
    s.low_y = std::min(s.low_y, y), s.high_y = std::max(s.high_y, y);
  }
  return s;
}

TEST(Framing, TheSphereFillsTheFrameWithTheMarginToSpare) {
  const Mesh sphere = uv_sphere();
  const auto f = frame_mesh(sphere, 1, {0, 0, 0}, {0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 1.0, 0.05);
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(f->forward[2], -1, 1e-9);
  // The sphere subtends asin(1 / 5) from the eye; its vertices a little less.
  const double expected = 2 * std::atan(std::tan(std::asin(0.2)) * 1.05) * 180 / std::numbers::pi;
  EXPECT_NEAR(f->vertical_fov_degrees, expected, 0.05);
  EXPECT_LT(f->near, 4.0);
  EXPECT_GT(f->near, 3.0);
  EXPECT_GT(f->far, 5.0);
  const Seen s = seen(sphere, 1, {0, 0, 0}, {0, 0, 5}, *f, 1.0);
  EXPECT_NEAR(s.high_y, 1 / 1.05, 1e-6) << "the limiting side: the margin exactly";
  EXPECT_NEAR(s.low_y, -1 / 1.05, 1e-6);
}

TEST(Framing, AnOffCentreMeshIsCentredByTurningNotMoving) {
  // A small box up and to the right of where the camera was aimed, in a wide picture.
  Mesh box;
  for (const float x : {1.0f, 1.4f})
    for (const float y : {0.5f, 0.6f})
      for (const float z : {-0.2f, 0.2f}) box.positions.push_back({x, y, z});
  const double aspect = 2.0;
  const Vec eye{0, 0, 5};
  const auto f = frame_mesh(box, 1, {0, 0, 0}, eye, {0, 0, 0}, {0, 1, 0}, aspect, 0.05);
  ASSERT_TRUE(f.has_value());
  EXPECT_GT(f->forward[0], 0.1) << "turned right";
  EXPECT_GT(f->forward[1], 0.05) << "and up";
  const Seen s = seen(box, 1, {0, 0, 0}, eye, *f, aspect);
  EXPECT_NEAR(s.low_x + s.high_x, 0, 1e-6) << "centred";
  EXPECT_NEAR(s.low_y + s.high_y, 0, 1e-6);
  // The box is wider than tall (0.4 by 0.1) even in a 2:1 frame: its width limits.
  EXPECT_NEAR(s.high_x, 1 / 1.05, 1e-6);
  EXPECT_LT(s.high_y, 1 / 1.05);
  EXPECT_GT(s.high_y, 0.2);
  // The same through a model transform: world = 2 * (p + (-1, 0, 0)).
  Mesh moved = box;
  for (auto& p : moved.positions) p = {p[0] / 2 + 1, p[1] / 2, p[2] / 2};
  const auto g = frame_mesh(moved, 2, {-1, 0, 0}, eye, {0, 0, 0}, {0, 1, 0}, aspect, 0.05);
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR(g->vertical_fov_degrees, f->vertical_fov_degrees, 1e-5) << "the positions' fp32 rounding apart";
}

TEST(Framing, ACameraTooCloseOrInsideIsRefused) {
  const Mesh sphere = uv_sphere();
  EXPECT_FALSE(frame_mesh(sphere, 1, {0, 0, 0}, {0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 1.0, 0.05)) << "inside";
  EXPECT_FALSE(frame_mesh(sphere, 1, {0, 0, 0}, {0, 0, 1.05}, {0, 0, 0}, {0, 1, 0}, 1.0, 0.05))
      << "would need about 145 degrees";
  EXPECT_TRUE(frame_mesh(sphere, 1, {0, 0, 0}, {0, 0, 2}, {0, 0, 0}, {0, 1, 0}, 1.0, 0.05));
  EXPECT_FALSE(frame_mesh(sphere, 1, {0, 0, 0}, {0, 0, 5}, {0, 0, 5}, {0, 1, 0}, 1.0, 0.05)) << "no direction";
  EXPECT_FALSE(frame_mesh(sphere, 1, {0, 0, 0}, {0, 5, 0}, {0, 0, 0}, {0, 1, 0}, 1.0, 0.05)) << "up along the view";
  EXPECT_FALSE(frame_mesh(Mesh{}, 1, {0, 0, 0}, {0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 1.0, 0.05)) << "no vertices";
}

TEST(Framing, AMeshThatIsAPointGetsTheNarrowestView) {
  Mesh point;
  point.positions = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  const auto f = frame_mesh(point, 1, {0, 0, 0}, {0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 1.0, 0.05);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->vertical_fov_degrees, kMinFramedFovDegrees);
  EXPECT_TRUE(std::isfinite(f->near) && f->near > 0);
}

}  // namespace
}  // namespace phongc
