#pragma once
// A tiny built-in monospace bitmap font for plots and legends (libpng draws no text
// and the project uses no font library). See font.cpp for the table.
#include <cstdint>

namespace phongc::image::font {

inline constexpr int kGlyphWidth = 5;   // Pixels per row; bit 4 of a row byte is the leftmost.
inline constexpr int kGlyphHeight = 9;  // Rows per glyph: 7 above the baseline, 2 for descenders.
inline constexpr int kCapHeight = 7;    // Height of capitals and digits (the baseline is under row 6).
inline constexpr int kAdvance = 6;      // Horizontal distance from one glyph to the next.

// The 9 row bytes of the glyph for `c`; characters outside printable ASCII
// (32..126) get the glyph for '?'.
const std::uint8_t* glyph(char c);

}  // namespace phongc::image::font
