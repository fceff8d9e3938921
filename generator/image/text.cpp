#include "image/text.h"

#include <stb/stb_easy_font.h>

#include <algorithm>

namespace phongc::image {
namespace {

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

}  // namespace

void draw_text(Rgba8& image, int x, int y, std::string_view text, std::array<std::uint8_t, 3> rgb, int scale) {
  for (const Quad& q : text_quads(text))
    for (int py = q.y0 * scale; py < q.y1 * scale; ++py)
      for (int px = q.x0 * scale; px < q.x1 * scale; ++px) image.set(x + px, y + py, rgb);
}

int text_width(std::string_view text, int scale) {
  int right = 0;
  for (const Quad& q : text_quads(text)) right = std::max(right, q.x1);
  return right * scale;
}

std::string elided(std::string_view text, int width, int scale) {
  if (text_width(text, scale) <= width) return std::string(text);
  const auto with_dots = [text](std::size_t keep) { return std::string(text.substr(0, keep)) + "..."; };
  if (text_width(with_dots(0), scale) > width) return {};
  // A longer prefix never has less ink: search for the longest that fits.
  std::size_t fits = 0, too_long = text.size();
  while (too_long - fits > 1) {
    const std::size_t middle = fits + (too_long - fits) / 2;
    (text_width(with_dots(middle), scale) <= width ? fits : too_long) = middle;
  }
  return with_dots(fits);
}

std::vector<std::string> wrapped(const std::vector<std::string>& phrases, int width, int scale) {
  std::vector<std::string> lines;
  for (const std::string& phrase : phrases) {
    if (!lines.empty() && text_width(lines.back() + "  " + phrase, scale) <= width) lines.back() += "  " + phrase;
    else lines.push_back(phrase);
  }
  return lines;
}

}  // namespace phongc::image
