// The pictures `phongc render` writes: sRGB codes, the display error, the
// heatmap's scales, text, layout and legend, and PNG bytes that read back as
// written.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "image/heatmap.h"
#include "image/png.h"
#include "image/text.h"

namespace phongc::image {
namespace {

TEST(Image, SrgbEncodesLinearValuesClamped) {
  EXPECT_EQ(srgb8(0), 0);
  EXPECT_EQ(srgb8(-1), 0);
  EXPECT_EQ(srgb8(std::numeric_limits<double>::quiet_NaN()), 0);
  EXPECT_EQ(srgb8(1), 255);
  EXPECT_EQ(srgb8(7.5), 255);
  EXPECT_EQ(srgb8(0.5), 188);      // 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354.
  EXPECT_EQ(srgb8(0.002), 7);      // The linear segment: 12.92 * 0.002 * 255 = 6.6.
  EXPECT_EQ(srgb8(0.21586), 128);  // Code 128 decodes to 0.21586.
}

TEST(Image, ViridisRunsFromPurpleToYellow) {
  EXPECT_EQ(viridis(0), (std::array<std::uint8_t, 3>{68, 1, 84}));
  EXPECT_EQ(viridis(-3), viridis(0));
  EXPECT_EQ(viridis(1), (std::array<std::uint8_t, 3>{253, 231, 37}));
  EXPECT_EQ(viridis(0.5), (std::array<std::uint8_t, 3>{33, 144, 141}));
  // Brighter (in green) all the way up.
  for (double t = 0; t < 1; t += 0.05) EXPECT_LE(viridis(t)[1], viridis(t + 0.05)[1]) << t;
}

TEST(Image, TheDisplayErrorIsInEightBitCodesAfterClamping) {
  EXPECT_EQ(display_error_lsb8({0.5, 0.25, 0}, {0.5, 0.25, 0}), 0);
  // Near 0.5 the encoding's slope is 1.055 / 2.4 * 0.5^(1/2.4 - 1) = 0.65864.
  EXPECT_NEAR(display_error_lsb8({0.5 + 1e-6, 0, 0}, {0.5, 0, 0}), 255 * 0.65864 * 1e-6, 1e-8);
  EXPECT_NEAR(display_error_lsb8({0, 0, 0.001}, {0, 0, 0}), 255 * 12.92 * 0.001, 1e-9) << "the linear segment";
  EXPECT_EQ(display_error_lsb8({1.5, 2, -1}, {1.2, 1, -0.5}), 0) << "the display clamps both";
  EXPECT_DOUBLE_EQ(display_error_lsb8({1, 0, 0}, {0, 0, 0}), 255);
}

TEST(Image, TheDiffScalesPlaceValuesOnTheBar) {
  EXPECT_EQ(bar_position(DiffScale::BoundLog, 1), 1);
  EXPECT_EQ(bar_position(DiffScale::BoundLog, 10), 1);
  EXPECT_NEAR(bar_position(DiffScale::BoundLog, 0.1), 0.75, 1e-12);
  EXPECT_NEAR(bar_position(DiffScale::BoundLog, 1e-4), 0, 1e-12);
  EXPECT_EQ(bar_position(DiffScale::BoundLog, 1e-9), 0) << "below the scale: its bottom";
  EXPECT_EQ(bar_position(DiffScale::BoundLog, 0), 0);
  EXPECT_EQ(bar_position(DiffScale::BoundLog, std::numeric_limits<double>::quiet_NaN()), 0);
  EXPECT_EQ(bar_position(DiffScale::BoundLinear, 0.5), 0.5);
  EXPECT_EQ(bar_position(DiffScale::BoundLinear, 2), 1);
  EXPECT_NEAR(bar_position(DiffScale::Lsb8Log, 1e-3), 0.5, 1e-12);
  EXPECT_EQ(bar_position(DiffScale::Lsb8Log, 3), 1);
  const auto labels = [](DiffScale scale) {
    std::vector<std::string> out;
    for (const Tick& t : ticks(scale))
      if (!t.label.empty()) out.push_back(t.label);
    return out;
  };
  EXPECT_EQ(labels(DiffScale::BoundLog), (std::vector<std::string>{"1e-4", "1e-3", "0.01", "0.1", "1"}));
  EXPECT_EQ(labels(DiffScale::BoundLinear), (std::vector<std::string>{"0", "0.25", "0.5", "0.75", "1"}));
  EXPECT_EQ(labels(DiffScale::Lsb8Log), (std::vector<std::string>{"1e-6", "1e-5", "1e-4", "1e-3", "0.01", "0.1", "1"}));
  EXPECT_EQ(ticks(DiffScale::BoundLog).size(), 5u + 4 * 8) << "2..9 within each decade";
  for (const std::string& name : diff_scale_names()) EXPECT_EQ(std::string(image::name(*diff_scale_named(name))), name);
  EXPECT_FALSE(diff_scale_named("log").has_value());
  EXPECT_EQ(value_text(DiffScale::BoundLog, 0.0612), "0.061 of bound");
  EXPECT_EQ(value_text(DiffScale::Lsb8Log, 0.00042), "0.00042 codes");
}

TEST(Image, TextIsCutAndWrappedToFit) {
  const int digit = text_width("0", 1);
  EXPECT_GT(digit, 0);
  EXPECT_EQ(text_width("00", 2), 2 * text_width("00", 1));
  EXPECT_EQ(elided("0000", 100, 1), "0000");
  const std::string cut = elided("0000000000", 6 * digit, 1);
  EXPECT_LT(cut.size(), 10u);
  EXPECT_TRUE(cut.ends_with("...")) << cut;
  EXPECT_LE(text_width(cut, 1), 6 * digit);
  EXPECT_EQ(elided("0000", 1, 1), "") << "not even the dots fit";
  const std::vector<std::string> lines = wrapped({"aa", "bb", "cc"}, text_width("aa  bb", 1), 1);
  EXPECT_EQ(lines, (std::vector<std::string>{"aa  bb", "cc"}));
}

// A heatmap's pixel (x, y) of the whole image.
std::array<std::uint8_t, 4> pixel_of(const Rgba8& map, std::uint32_t x, std::uint32_t y) {
  const std::uint8_t* p = &map.pixels[(std::size_t{y} * map.width + x) * 4];
  return {p[0], p[1], p[2], p[3]};
}
std::array<std::uint8_t, 4> opaque(std::array<std::uint8_t, 3> rgb) { return {rgb[0], rgb[1], rgb[2], 255}; }

HeatmapRequest request_of(std::uint32_t w, std::uint32_t h, DiffScale scale) {
  HeatmapRequest r;
  r.width = w;
  r.height = h;
  r.scale = scale;
  r.pixels.resize(std::size_t{w} * h);
  r.title = {"studio.json", "fp32", "sphere", fmt::format("{}x{}", w, h)};
  return r;
}

TEST(Image, TheHeatmapPutsThePictureBesideItsLegendUnderATitle) {
  const std::uint32_t w = 256, h = 200;
  HeatmapRequest r = request_of(w, h, DiffScale::BoundLog);
  for (std::uint32_t x = 0; x < 100; ++x) r.pixels[100 * w + x] = HeatmapPixel{std::pow(10.0, -4.0 + x / 25.0), false};
  r.pixels[150 * w + 10] = HeatmapPixel{0.5, true};
  r.pixels[150 * w + 11] = HeatmapPixel{std::numeric_limits<double>::infinity(), true};
  r.pixels[150 * w + 12] = HeatmapPixel{0, false};
  auto map = error_heatmap(r);
  ASSERT_TRUE(map.ok()) << format(map.errors());
  ASSERT_GT(map->width, w) << "the legend beside the picture";
  ASSERT_GT(map->height, h) << "the title above it";
  const std::uint32_t top = map->height - h;  // The picture's first row.
  for (std::size_t i = 3; i < map->pixels.size(); i += 4) ASSERT_EQ(map->pixels[i], 255) << "opaque";
  // The picture, one to one: the scale's colours, magenta beyond the bound,
  // the bottom colour below the scale, grey where nothing was drawn.
  EXPECT_EQ(pixel_of(*map, 0, top + 100), opaque(viridis(0)));
  EXPECT_EQ(pixel_of(*map, 50, top + 100), opaque(viridis(0.5)));
  EXPECT_EQ(pixel_of(*map, 10, top + 150), opaque(kBeyondBound)) << "outside its bound, whatever the value";
  EXPECT_EQ(pixel_of(*map, 11, top + 150), opaque(kBeyondBound));
  EXPECT_EQ(pixel_of(*map, 12, top + 150), opaque(viridis(0)));
  EXPECT_EQ(pixel_of(*map, 200, top + 20), opaque(kUncovered));
  // The legend beside the picture at its height: the bar runs from viridis(0)
  // at its bottom to viridis(1) at its top; the swatch is magenta.
  std::optional<std::uint32_t> bar_x;
  for (std::uint32_t x = w; x < map->width && !bar_x; ++x)
    for (std::uint32_t y = top; y < map->height && !bar_x; ++y)
      if (pixel_of(*map, x, y) == opaque(viridis(1))) bar_x = x;
  ASSERT_TRUE(bar_x.has_value());
  std::vector<std::array<std::uint8_t, 4>> column;
  for (std::uint32_t y = top; y < map->height; ++y) column.push_back(pixel_of(*map, *bar_x, y));
  // The first row of the column whose colour is `rgb` (within rounding).
  const auto first = [&](std::array<std::uint8_t, 3> rgb) {
    return std::find_if(column.begin(), column.end(),
                        [rgb](const std::array<std::uint8_t, 4>& p) {
                          return std::abs(p[0] - rgb[0]) + std::abs(p[1] - rgb[1]) + std::abs(p[2] - rgb[2]) <= 6;
                        }) -
           column.begin();
  };
  EXPECT_LT(first(viridis(1)), first(viridis(0.5)));
  EXPECT_LT(first(viridis(0.5)), first(viridis(0)));
  EXPECT_LT(first(viridis(0)), first(kBeyondBound)) << "the swatch under the bar";
  EXPECT_LT(first(kBeyondBound), static_cast<std::ptrdiff_t>(column.size()));
  for (std::uint32_t y = 0; y < top; ++y)
    EXPECT_NE(pixel_of(*map, *bar_x, y), opaque(viridis(1))) << "not in the title";
  // Light text in the legend (labels) and in the title.
  const auto text_in = [&](std::uint32_t x0, std::uint32_t x1, std::uint32_t y0, std::uint32_t y1) {
    int n = 0;
    for (std::uint32_t y = y0; y < y1; ++y)
      for (std::uint32_t x = x0; x < x1; ++x) n += pixel_of(*map, x, y) == opaque({240, 240, 240});
    return n;
  };
  EXPECT_GT(text_in(*bar_x + 1, map->width, top, map->height), 100);
  EXPECT_GT(text_in(0, map->width, 0, top), 200);
  // Deterministic.
  auto again = error_heatmap(r);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->pixels, map->pixels);
}

TEST(Image, TheWorstPixelIsRingedAndKeepsItsColour) {
  const std::uint32_t w = 128, h = 128;
  HeatmapRequest r = request_of(w, h, DiffScale::BoundLinear);
  for (std::uint32_t y = 40; y < 90; ++y)
    for (std::uint32_t x = 40; x < 90; ++x) r.pixels[y * w + x] = HeatmapPixel{0.25, false};
  r.pixels[64 * w + 70] = HeatmapPixel{0.75, false};
  r.pixels[80 * w + 50] = HeatmapPixel{0.75, false};  // As bad, later in row order: not the one ringed.
  auto map = error_heatmap(r);
  ASSERT_TRUE(map.ok()) << format(map.errors());
  const std::uint32_t top = map->height - h;
  EXPECT_EQ(pixel_of(*map, 70, top + 64), opaque(viridis(0.75)));
  int white = 0, black = 0;
  for (std::uint32_t y = top + 54; y < top + 75; ++y) {
    for (std::uint32_t x = 60; x < 81; ++x) {
      white += pixel_of(*map, x, y) == opaque({255, 255, 255});
      black += pixel_of(*map, x, y) == opaque({0, 0, 0});
    }
  }
  EXPECT_GT(white, 12);
  EXPECT_GT(black, 12);
  EXPECT_EQ(pixel_of(*map, 50, top + 80), opaque(viridis(0.75)));
  EXPECT_EQ(pixel_of(*map, 50, top + 75), opaque(viridis(0.25))) << "no ring round the second";
}

TEST(Image, AHeatmapOfAnySizeIsDrawnAndTooLargeOnesAreRefused) {
  for (const std::uint32_t w : {1u, 2u, 3u, 7u, 31u, 32u, 33u, 64u, 200u}) {
    for (const std::uint32_t h : {1u, 2u, 5u, 16u, 40u, 48u, 64u, 129u}) {
      HeatmapRequest r = request_of(w, h, DiffScale::Lsb8Log);
      r.pixels[0] = HeatmapPixel{0.5, false};
      r.pixels.back() = HeatmapPixel{2, true};
      auto map = error_heatmap(r);
      ASSERT_TRUE(map.ok()) << w << "x" << h;
      EXPECT_GE(map->width, w);
      EXPECT_GE(map->height, h);
      EXPECT_LE(map->height, h + 120) << "a title no taller than four lines";
      EXPECT_EQ(pixel_of(*map, w - 1, map->height - 1), opaque(kBeyondBound)) << w << "x" << h;
    }
  }
  for (const auto& [w, h] : {std::pair{1u, 2048u}, std::pair{2048u, 1u}, std::pair{2048u, 2048u}}) {
    auto map = error_heatmap(request_of(w, h, DiffScale::BoundLog));
    ASSERT_TRUE(map.ok()) << w << "x" << h;
  }
  auto huge = error_heatmap(request_of(2049, 4, DiffScale::BoundLog));
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.errors()[0].id, diag::Misuse::def.id);
  HeatmapRequest short_of_pixels = request_of(4, 4, DiffScale::BoundLog);
  short_of_pixels.pixels.pop_back();
  EXPECT_FALSE(error_heatmap(short_of_pixels).ok());
  EXPECT_FALSE(error_heatmap(request_of(0, 4, DiffScale::BoundLog)).ok());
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
