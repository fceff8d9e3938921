// The pictures `phongc render` writes: sRGB codes, the heatmap's colour
// scale and legend, and PNG bytes that read back as written.
#include <gtest/gtest.h>

#include <limits>

#include "image/heatmap.h"
#include "image/png.h"

namespace phongc::image {
namespace {

TEST(Image, SrgbEncodesLinearValuesClamped) {
  EXPECT_EQ(srgb8(0), 0);
  EXPECT_EQ(srgb8(-1), 0);
  EXPECT_EQ(srgb8(std::numeric_limits<double>::quiet_NaN()), 0);
  EXPECT_EQ(srgb8(1), 255);
  EXPECT_EQ(srgb8(7.5), 255);
  EXPECT_EQ(srgb8(0.5), 188);         // 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354.
  EXPECT_EQ(srgb8(0.002), 7);         // The linear segment: 12.92 * 0.002 * 255 = 6.6.
  EXPECT_EQ(srgb8(0.21586), 128);     // Code 128 decodes to 0.21586.
}

TEST(Image, ViridisRunsFromPurpleToYellow) {
  EXPECT_EQ(viridis(0), (std::array<std::uint8_t, 3>{68, 1, 84}));
  EXPECT_EQ(viridis(-3), viridis(0));
  EXPECT_EQ(viridis(1), (std::array<std::uint8_t, 3>{253, 231, 37}));
  EXPECT_EQ(viridis(0.5), (std::array<std::uint8_t, 3>{33, 144, 141}));
  // Brighter (in green) all the way up.
  for (double t = 0; t < 1; t += 0.05) EXPECT_LE(viridis(t)[1], viridis(t + 0.05)[1]) << t;
}

TEST(Image, TheHeatmapColoursEachCoveredPixelAndAddsALegend) {
  const std::uint32_t w = 64, h = 8;
  std::vector<std::optional<double>> ratios(w * h);
  ratios[0] = 0.0;
  ratios[1] = 1.0;
  ratios[2] = 1.5;
  ratios[3] = std::numeric_limits<double>::infinity();
  const Rgba8 map = bound_heatmap(w, h, ratios);
  EXPECT_EQ(map.width, w);
  EXPECT_EQ(map.height, h + legend_height(w));
  const auto pixel = [&](std::uint32_t x, std::uint32_t y) {
    const std::uint8_t* p = &map.pixels[(y * w + x) * 4];
    return std::array<std::uint8_t, 4>{p[0], p[1], p[2], p[3]};
  };
  EXPECT_EQ(pixel(0, 0), (std::array<std::uint8_t, 4>{68, 1, 84, 255}));
  EXPECT_EQ(pixel(1, 0), (std::array<std::uint8_t, 4>{253, 231, 37, 255}));
  EXPECT_EQ(pixel(2, 0), (std::array<std::uint8_t, 4>{255, 0, 255, 255}));
  EXPECT_EQ(pixel(3, 0), (std::array<std::uint8_t, 4>{255, 0, 255, 255}));
  EXPECT_EQ(pixel(4, 0)[3], 0) << "uncovered: transparent";
  // The legend: opaque; the bar starts at the scale's 0, a magenta block at the right.
  for (std::uint32_t y = h; y < map.height; ++y) EXPECT_EQ(pixel(w / 2, y)[3], 255);
  EXPECT_EQ(pixel(3, h + 4), (std::array<std::uint8_t, 4>{68, 1, 84, 255}));
  EXPECT_EQ(pixel(w - 5, h + 4), (std::array<std::uint8_t, 4>{255, 0, 255, 255}));
  // Labels are drawn in light text under the bar.
  int text = 0;
  for (std::uint32_t y = h + 12; y < map.height; ++y)
    for (std::uint32_t x = 0; x < w; ++x) text += pixel(x, y)[0] == 240;
  EXPECT_GT(text, 10);
}

TEST(Image, PngsReadBackAsWritten) {
  Rgba8 picture(5, 3);
  picture.set(0, 0, {1, 2, 3}, 4);
  picture.set(4, 2, {250, 251, 252});
  auto png = encode_png(picture.width, picture.height, PngColor::Rgba, picture.pixels);
  ASSERT_TRUE(png.ok()) << format(png.errors());
  auto again = encode_png(picture.width, picture.height, PngColor::Rgba, picture.pixels);
  EXPECT_EQ(*png, *again) << "deterministic";
  auto decoded = decode_png(*png, "picture.png");
  ASSERT_TRUE(decoded.ok()) << format(decoded.errors());
  EXPECT_EQ(decoded->width, 5u);
  EXPECT_EQ(decoded->height, 3u);
  EXPECT_EQ(decoded->rgba, picture.pixels);
  // RGB reads back opaque.
  auto rgb = encode_png(2, 1, PngColor::Rgb, {10, 20, 30, 40, 50, 60});
  ASSERT_TRUE(rgb.ok());
  EXPECT_EQ(decode_png(*rgb, "rgb.png")->rgba, (std::vector<std::uint8_t>{10, 20, 30, 255, 40, 50, 60, 255}));
}

TEST(Image, WhatIsNotAPngIsAnInputError) {
  auto decoded = decode_png("GIF89a...", "cat.gif");
  ASSERT_FALSE(decoded.ok());
  EXPECT_EQ(decoded.errors()[0].id, diag::ImageUnreadable::def.id);
  EXPECT_EQ(decoded.errors()[0].file, "cat.gif");
  EXPECT_EQ(exit_status(decoded.errors()), 2);
  EXPECT_FALSE(encode_png(2, 2, PngColor::Rgb, {1, 2, 3}).ok()) << "too few bytes";
  EXPECT_FALSE(encode_png(0, 2, PngColor::Rgb, {}).ok());
}

}  // namespace
}  // namespace phongc::image
