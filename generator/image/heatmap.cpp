#include "image/heatmap.h"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace phongc::image {
namespace {

constexpr std::array<std::array<std::uint8_t, 3>, 9> kViridis{{
    {68, 1, 84},
    {71, 44, 122},
    {59, 81, 139},
    {44, 113, 142},
    {33, 144, 141},
    {39, 173, 129},
    {92, 200, 99},
    {170, 220, 50},
    {253, 231, 37},
}};
constexpr std::array<std::uint8_t, 3> kLegendBackground{32, 32, 32};
constexpr std::array<std::uint8_t, 3> kLegendText{240, 240, 240};

int font_scale(std::uint32_t width) { return width >= 192 ? 2 : 1; }

// Rows of stb_easy_font's digits and '>' (the legend's labels), from the top
// of its line; letters with descenders reach 2 rows lower.
constexpr int kLabelRows = 7;
constexpr int kDescenderRows = 2;

// stb_easy_font's quads for `text` at (0, 0), 4 vertices of (x, y, z, rgba)
// each: axis-aligned rectangles on whole font pixels, corners 0 and 2 the
// top left and bottom right. It reads only printable ASCII (32..126), so any
// other byte becomes '?'.
struct Quad {
  int x0, y0, x1, y1;  // Font pixels, x1 and y1 exclusive.
};
std::vector<Quad> text_quads(std::string_view text) {
  std::string printable(text);
  for (char& c : printable)
    if (c < 32 || c > 126) c = '?';
  constexpr std::size_t kMaxQuadsPerChar = 11;  // The most any glyph of the table has ('X').
  struct Vertex {
    float x, y, z;
    std::uint8_t rgba[4];
  };
  static_assert(sizeof(Vertex) == 16, "stb_easy_font's vertex layout");
  std::vector<Vertex> vertices(4 * kMaxQuadsPerChar * printable.size());
  const int n = stb_easy_font_print(0, 0, printable.data(), nullptr, vertices.data(),
                                    static_cast<int>(vertices.size() * sizeof(Vertex)));
  std::vector<Quad> quads;
  for (int q = 0; q < n; ++q) {
    const Vertex& a = vertices[4 * q];
    const Vertex& b = vertices[4 * q + 2];
    quads.push_back({static_cast<int>(a.x), static_cast<int>(a.y), static_cast<int>(b.x), static_cast<int>(b.y)});
  }
  return quads;
}

// Width of the text's ink, in image pixels.
int text_width(std::string_view text, int scale) {
  int right = 0;
  for (const Quad& q : text_quads(text)) right = std::max(right, q.x1);
  return right * scale;
}

}  // namespace

void Rgba8::set(int x, int y, std::array<std::uint8_t, 3> rgb, std::uint8_t alpha) {
  if (x < 0 || y < 0 || x >= static_cast<int>(width) || y >= static_cast<int>(height)) return;
  std::uint8_t* p = pixels.data() + (static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x)) * 4;
  p[0] = rgb[0], p[1] = rgb[1], p[2] = rgb[2], p[3] = alpha;
}

std::uint8_t srgb8(double linear) {
  if (!(linear > 0)) return 0;
  const double v = std::min(linear, 1.0);
  const double encoded = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(encoded * 255));
}

std::array<std::uint8_t, 3> viridis(double t) {
  if (!(t > 0)) return kViridis.front();
  if (t >= 1) return kViridis.back();
  const double at = t * (kViridis.size() - 1);
  const auto i = static_cast<std::size_t>(at);
  const double f = at - static_cast<double>(i);
  std::array<std::uint8_t, 3> out{};
  for (int c = 0; c < 3; ++c)
    out[c] = static_cast<std::uint8_t>(std::lround(kViridis[i][c] + (kViridis[i + 1][c] - kViridis[i][c]) * f));
  return out;
}

void draw_text(Rgba8& image, int x, int y, std::string_view text, std::array<std::uint8_t, 3> rgb, int scale) {
  for (const Quad& q : text_quads(text))
    for (int py = q.y0 * scale; py < q.y1 * scale; ++py)
      for (int px = q.x0 * scale; px < q.x1 * scale; ++px) image.set(x + px, y + py, rgb);
}

std::uint32_t legend_height(std::uint32_t width) {
  const int scale = font_scale(width);
  // Under the labels room for descenders too, so the strip has even margins.
  const int labels = width >= 32 ? 2 * scale + (kLabelRows + kDescenderRows) * scale : 0;
  return static_cast<std::uint32_t>(3 + 8 * scale + labels + 3);
}

Rgba8 bound_heatmap(std::uint32_t width, std::uint32_t height, const std::vector<std::optional<double>>& ratios) {
  Rgba8 image(width, height + legend_height(width));
  for (std::uint32_t y = 0; y < height; ++y) {
    for (std::uint32_t x = 0; x < width; ++x) {
      const auto& r = ratios.at(std::size_t{y} * width + x);
      if (r) image.set(static_cast<int>(x), static_cast<int>(y), *r <= 1 ? viridis(*r) : kBeyondBound);
    }
  }
  // The legend: background, bar [0, 1], the block beyond, labels.
  const int w = static_cast<int>(width), top = static_cast<int>(height), scale = font_scale(width);
  for (int y = top; y < static_cast<int>(image.height); ++y)
    for (int x = 0; x < w; ++x) image.set(x, y, kLegendBackground);
  const int margin = std::min(3 * scale, std::max(0, w / 8));
  const int block = std::max(1, std::max(14 * scale, w / 6));
  const int bar_end = std::max(margin + 1, w - margin - block - 2 * scale);  // Exclusive.
  const int bar_top = top + 3, bar_bottom = bar_top + 8 * scale;
  for (int x = margin; x < bar_end; ++x) {
    const double t = bar_end - margin > 1 ? double(x - margin) / (bar_end - margin - 1) : 0;
    for (int y = bar_top; y < bar_bottom; ++y) image.set(x, y, viridis(t));
  }
  for (int x = bar_end + 2 * scale; x < w - margin; ++x)
    for (int y = bar_top; y < bar_bottom; ++y) image.set(x, y, kBeyondBound);
  if (w < 32) return image;
  const int label_top = bar_bottom + 2 * scale;
  draw_text(image, margin, label_top, "0", kLegendText, scale);
  draw_text(image, bar_end - 1 - text_width("1", scale) / 2, label_top, "1", kLegendText, scale);
  const int block_centre = (bar_end + 2 * scale + w - margin) / 2;
  draw_text(image, block_centre - text_width(">1", scale) / 2, label_top, ">1", kLegendText, scale);
  return image;
}

}  // namespace phongc::image
