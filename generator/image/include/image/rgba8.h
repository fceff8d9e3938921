#pragma once
// The 8-bit pictures `phongc render` writes, and the sRGB encoding that
// turns its linear colours into them.
#include <array>
#include <cstdint>
#include <vector>

namespace phongc::image {

// An 8-bit RGBA image, rows from the top, 4 bytes a pixel; transparent black
// when made. The caller keeps width * height * 4 within memory (heatmap.h's
// and render's sizes are at most limits.h's kMaxRenderSide a side, plus the
// legend).
struct Rgba8 {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> pixels;

  Rgba8(std::uint32_t w, std::uint32_t h) : width(w), height(h), pixels(std::size_t{w} * h * 4, 0) {}
  // Outside the image is ignored.
  void set(int x, int y, std::array<std::uint8_t, 3> rgb, std::uint8_t alpha = 255);
};

// The sRGB encoding of a linear value clamped to [0, 1] (IEC 61966-2-1:
// 12.92 x up to 0.0031308, else 1.055 x^(1/2.4) - 0.055), in [0, 1]. NaN
// gives 0, as a NaN colour shows.
double srgb_encode(double linear);
// The same as the nearest 8-bit code: what the picture stores.
std::uint8_t srgb8(double linear);

// How far apart `color` and `reference` (linear) are on an 8-bit sRGB
// display, in codes (LSBs): the largest over the channels of
// 255 |srgb_encode(color) - srgb_encode(reference)|, before rounding to
// codes, so that 0.001 means a thousandth of a code. Both are clamped to
// [0, 1] as the display clamps them: beyond 1 nothing shows.
double display_error_lsb8(const std::array<double, 3>& color, const std::array<double, 3>& reference);

}  // namespace phongc::image
