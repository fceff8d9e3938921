// generator/pipeline/view: how a render sees its mesh.
#include "pipeline/view.h"

#include <gtest/gtest.h>

namespace phongc {
namespace {

TEST(View, LooksAtTheMeshFromTheScenesCamera) {
  RenderSettings settings;
  settings.width = settings.height = 64;
  const View far = view_for({0, 0, 5}, uv_sphere(), settings);
  EXPECT_EQ(far.eye, (std::array<double, 3>{0, 0, 5}));  // Far enough: the camera itself.
  EXPECT_EQ(far.up, (std::array<double, 3>{0, 1, 0}));
  EXPECT_LT(far.near, 4.0);
  EXPECT_GT(far.far, 6.0);
  const View close = view_for({0, 0, 1}, uv_sphere(), settings);  // ambient_only's camera, on the sphere.
  EXPECT_DOUBLE_EQ(close.eye[2], close.fit_distance);
  EXPECT_GT(close.near, 0.0);
  const View above = view_for({0, 4, 0}, uv_sphere(), settings);
  EXPECT_EQ(above.up, (std::array<double, 3>{0, 0, 1}));
}

}  // namespace
}  // namespace phongc
