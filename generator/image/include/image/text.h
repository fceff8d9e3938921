#pragma once
// Text in pictures: stb_easy_font's bitmap font (Debian's libstb-dev), drawn
// `scale` image pixels per font pixel, so that it stays legible as pictures
// grow. Printable ASCII; any other byte shows as '?'.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "image/rgba8.h"

namespace phongc::image {

// Font pixels of a line: digits and capitals fill kGlyphRows from its top,
// lowercase letters with descenders reach kDescenderRows lower.
inline constexpr int kGlyphRows = 7;
inline constexpr int kDescenderRows = 2;
inline constexpr int kLineRows = kGlyphRows + kDescenderRows;

// (x, y) is the top left of the first glyph; what falls outside the image
// is clipped.
void draw_text(Rgba8& image, int x, int y, std::string_view text, std::array<std::uint8_t, 3> rgb, int scale = 1);

// Width of the text's ink, in image pixels.
int text_width(std::string_view text, int scale);

// `text` if it fits in `width` pixels at `scale`, else its longest prefix
// that fits with "..." after it, else "" (not even "..." fits).
std::string elided(std::string_view text, int width, int scale);

// `phrases` set in lines of at most `width` pixels at `scale`, greedily,
// two spaces between phrases on a line; a phrase is never broken, so one
// wider than `width` makes a line of its own that does not fit.
std::vector<std::string> wrapped(const std::vector<std::string>& phrases, int width, int scale);

}  // namespace phongc::image
