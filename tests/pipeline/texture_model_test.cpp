// generator/pipeline/texture_model: what Vulkan's sampler may return.
#include "pipeline/texture_model.h"

#include <gtest/gtest.h>

namespace phongc {
namespace {

TEST(TextureModel, LinearTexelRangeFollowsVulkansBilinearRule) {
  RenderTexture t;
  t.width = 2;
  t.height = 1;
  t.texels = {{0, 0, 0, 1}, {1, 0.5f, 0.25f, 1}};
  const auto inside = [](const TexelRange& r, std::array<double, 3> v) {
    for (int c = 0; c < 3; ++c)
      if (!(r.low[c] <= v[c] && v[c] <= r.high[c])) return false;
    return true;
  };
  // At a texel's centre (u = 1/4): that texel, within the quantum's reach of
  // its neighbour: 2^-8 of the difference.
  const TexelRange centre = linear_texel_range(t, {0.25f, 0.5f}, 8);
  EXPECT_TRUE(inside(centre, {0, 0, 0}));
  EXPECT_NEAR(centre.high[0], 1.0 / 256, 1e-5);
  EXPECT_LT(centre.high[0], 1.0 / 200);
  // Half-way between the centres (u = 1/2): the average.
  const TexelRange middle = linear_texel_range(t, {0.5f, 0.5f}, 8);
  EXPECT_TRUE(inside(middle, {0.5, 0.25, 0.125}));
  EXPECT_FALSE(inside(middle, {0.45, 0.25, 0.125}));
  // More sub-texel bits, a narrower range.
  const TexelRange fine = linear_texel_range(t, {0.5f, 0.5f}, 16);
  EXPECT_LT(fine.high[0] - fine.low[0], middle.high[0] - middle.low[0]);
  // Past the edge, clamp-to-edge: the edge texel alone.
  const TexelRange clamped = linear_texel_range(t, {1.5f, 0.5f}, 8);
  EXPECT_TRUE(inside(clamped, {1, 0.5, 0.25}));
  EXPECT_LT(clamped.high[0] - clamped.low[0], 1e-6);
}

}  // namespace
}  // namespace phongc
