#pragma once
// Pictures `phongc render` writes: linear colours encoded as sRGB, and each
// pixel's error as a fraction of its bound on a colour scale with a legend.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace phongc::image {

// An 8-bit RGBA image, rows from the top, 4 bytes a pixel; transparent black
// when made.
struct Rgba8 {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> pixels;

  Rgba8(std::uint32_t w, std::uint32_t h) : width(w), height(h), pixels(std::size_t{w} * h * 4, 0) {}
  // Outside the image is ignored.
  void set(int x, int y, std::array<std::uint8_t, 3> rgb, std::uint8_t alpha = 255);
};

// The sRGB encoding of a linear value clamped to [0, 1] (IEC 61966-2-1:
// 12.92 x up to 0.0031308, else 1.055 x^(1/2.4) - 0.055), as the nearest
// 8-bit code. NaN gives 0.
std::uint8_t srgb8(double linear);

// The colour scale of the heatmap: viridis (matplotlib's, through nine
// anchors at 0, 1/8, ..., 1, linearly between), dark purple at 0 to yellow
// at 1; `t` is clamped to [0, 1].
std::array<std::uint8_t, 3> viridis(double t);
// Pixels outside their bound (a ratio above 1, or not finite).
inline constexpr std::array<std::uint8_t, 3> kBeyondBound{255, 0, 255};

// Text in stb_easy_font's bitmap font (Debian's libstb-dev), `scale` pixels
// per font pixel; (x, y) is the top left of the first glyph. Printable ASCII;
// any other byte shows as '?'.
void draw_text(Rgba8& image, int x, int y, std::string_view text, std::array<std::uint8_t, 3> rgb, int scale = 1);

// The heatmap: `ratios` has width * height entries, row by row from the top;
// a pixel with one is viridis(ratio) when ratio <= 1 and kBeyondBound
// otherwise, one without is transparent. Below the picture a legend strip
// (opaque, dark): the colour bar from 0 to 1 and a kBeyondBound block, with
// "0", "1" and ">1" under them (labels from 32 pixels of width on; the font
// doubled from 192).
Rgba8 bound_heatmap(std::uint32_t width, std::uint32_t height, const std::vector<std::optional<double>>& ratios);

// The legend strip's height for an image `width` pixels wide.
std::uint32_t legend_height(std::uint32_t width);

}  // namespace phongc::image
