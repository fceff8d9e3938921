#pragma once
// Stage beside report: 8-bit images as PNG (libpng), for `phongc render`'s
// pictures and the report's plots. Deterministic: the same pixels give the
// same bytes (no time or text chunks, fixed compression settings); the
// pixels are marked sRGB.
#include <cstdint>
#include <string>
#include <vector>

#include "common/diagnostic.h"

namespace phongc::image {

enum class PngColor { Rgb, Rgba };

// `pixels` holds width * height pixels of 3 (Rgb) or 4 (Rgba) bytes, row
// by row from the top. Fails (Misuse) for a size of 0 or a pixel count that
// does not match, or a libpng error.
Result<std::string> encode_png(std::uint32_t width, std::uint32_t height, PngColor color,
                               const std::vector<std::uint8_t>& pixels);

// A PNG read whole (libpng's low-level API), any colour type, depth and
// interlace, as 8-bit RGBA rows from the top, the file's codes unconverted
// (docs/rendering.md, textures: palette and grey expanded, 16-bit channels rounded to
// 8, tRNS as alpha, no alpha: 255; gAMA, cHRM, sRGB and iCCP ignored). The
// header is checked against limits.h's texture limits before a pixel is
// decoded. A refusal is ImageUnreadable or ImageOverLimit (input errors)
// naming `file`.
struct DecodedImage {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> rgba;
};
Result<DecodedImage> decode_png(const std::string& bytes, const std::string& file);

}  // namespace phongc::image
