// Every kind of PNG a texture may be, written here with libpng's writer,
// decoded to exactly the 8-bit RGBA codes docs/rendering.md states: no
// gamma or colour-space conversion whatever chunks the file carries; and
// headers over the limits refused before a pixel is decoded.
#include <png.h>
#include <zlib.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/limits.h"
#include "image/png.h"

namespace phongc::image {
namespace {

struct PngSpec {
  std::uint32_t width = 1;
  std::uint32_t height = 1;
  int bit_depth = 8;
  int color_type = PNG_COLOR_TYPE_RGB;
  int interlace = PNG_INTERLACE_NONE;
  std::vector<png_color> palette{};
  std::vector<png_byte> palette_alpha{};      // tRNS for a palette image.
  std::optional<png_color_16> transparent{};  // tRNS for grey or RGB.
  // Samples row by row, each channel one value of bit_depth bits (packed
  // by libpng below 8 bits, big-endian at 16).
  std::vector<std::uint16_t> samples{};
};

void append(png_structp png, png_bytep data, std::size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}
void flush(png_structp) {}

int channels(int color_type) {
  switch (color_type) {
    case PNG_COLOR_TYPE_GRAY: return 1;
    case PNG_COLOR_TYPE_GRAY_ALPHA: return 2;
    case PNG_COLOR_TYPE_RGB: return 3;
    case PNG_COLOR_TYPE_RGB_ALPHA: return 4;
    default: return 1;  // Palette indices.
  }
}

// The rows as libpng takes them: samples packed into bytes.
std::vector<std::vector<png_byte>> packed_rows(const PngSpec& spec) {
  const std::size_t per_row = spec.width * static_cast<std::size_t>(channels(spec.color_type));
  std::vector<std::vector<png_byte>> rows(spec.height);
  for (std::uint32_t y = 0; y < spec.height; ++y) {
    auto& row = rows[y];
    row.assign((per_row * static_cast<std::size_t>(spec.bit_depth) + 7) / 8, 0);
    for (std::size_t i = 0; i < per_row; ++i) {
      const std::uint16_t v = spec.samples[y * per_row + i];
      if (spec.bit_depth == 16) {
        row[2 * i] = static_cast<png_byte>(v >> 8);
        row[2 * i + 1] = static_cast<png_byte>(v & 0xff);
      } else {
        const std::size_t bit = i * static_cast<std::size_t>(spec.bit_depth);
        row[bit / 8] |= static_cast<png_byte>(v << (8 - spec.bit_depth - bit % 8));
      }
    }
  }
  return rows;
}

// The libpng calls, apart from anything with a destructor (a libpng error longjmps here).
bool write_png(png_structp png, png_infop info, const PngSpec* spec, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, spec->width, spec->height, spec->bit_depth, spec->color_type, spec->interlace,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!spec->palette.empty()) png_set_PLTE(png, info, spec->palette.data(), static_cast<int>(spec->palette.size()));
  if (!spec->palette_alpha.empty())
    png_set_tRNS(png, info, spec->palette_alpha.data(), static_cast<int>(spec->palette_alpha.size()), nullptr);
  if (spec->transparent) png_set_tRNS(png, info, nullptr, 0, &*spec->transparent);
  png_set_rows(png, info, rows);
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  return true;
}

std::string encode(const PngSpec& spec) {
  std::string bytes;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_set_write_fn(png, &bytes, append, flush);
  auto rows = packed_rows(spec);
  std::vector<png_bytep> pointers;
  for (auto& row : rows) pointers.push_back(row.data());
  const bool ok = write_png(png, info, &spec, pointers.data());
  png_destroy_write_struct(&png, &info);
  EXPECT_TRUE(ok);
  return bytes;
}

std::string word(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

// A chunk with its length and CRC.
std::string chunk(const std::string& type, const std::string& data) {
  const std::string body = type + data;
  const auto crc =
      static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size())));
  return word(static_cast<std::uint32_t>(data.size())) + body + word(crc);
}

// `png` with `chunks` inserted after its IHDR (8 bytes of signature and 25 of IHDR).
std::string with_chunks(const std::string& png, const std::string& chunks) {
  return png.substr(0, 33) + chunks + png.substr(33);
}

std::vector<std::uint8_t> decoded(const std::string& png) {
  auto image = decode_png(png, "texture.png");
  EXPECT_TRUE(image.ok()) << format(image.errors());
  return image.ok() ? image->rgba : std::vector<std::uint8_t>{};
}

using Rgba = std::vector<std::uint8_t>;

TEST(PngKinds, EightBitRgbAndRgbaAreTheirCodes) {
  EXPECT_EQ(decoded(encode({.width = 2, .samples = {0, 128, 255, 1, 2, 3}})), (Rgba{0, 128, 255, 255, 1, 2, 3, 255}));
  EXPECT_EQ(decoded(encode({.width = 1, .color_type = PNG_COLOR_TYPE_RGB_ALPHA, .samples = {10, 128, 250, 7}})),
            (Rgba{10, 128, 250, 7}));
}

TEST(PngKinds, ColourSpaceChunksAreIgnored) {
  // gAMA 1.0 (linear) and 1/2.2, sRGB, cHRM and an iCCP profile that is not
  // even valid: 128 still reads 128 (converted from gAMA 1.0 to sRGB, as
  // libpng's simplified reader does, it would read 186).
  const std::string png = encode({.width = 2, .samples = {128, 64, 32, 255, 0, 200}});
  const std::string gama = chunk("gAMA", word(100000)) + chunk("gAMA", word(45455));
  const std::string srgb = chunk("sRGB", std::string(1, '\0'));
  std::string chrm_data;
  for (const std::uint32_t v : {31270u, 32900u, 64000u, 33000u, 30000u, 60000u, 15000u, 6000u}) chrm_data += word(v);
  const std::string chrm = chunk("cHRM", chrm_data);
  const std::string iccp = chunk("iCCP", std::string("profile") + '\0' + '\0' + "not zlib data");
  for (const std::string& chunks : {gama, srgb, chrm, iccp, gama + chrm})
    EXPECT_EQ(decoded(with_chunks(png, chunks)), (Rgba{128, 64, 32, 255, 255, 0, 200, 255}));
}

// libpng's rounding of 16 bits to 8: the nearest code, (c * 255 + 32895) >> 16.
std::uint8_t rounded(std::uint32_t c) { return static_cast<std::uint8_t>((c * 255 + 32895) >> 16); }

TEST(PngKinds, SixteenBitChannelsRoundToTheNearestEightBitCode) {
  // Every 16-bit value once, as grey: 256 x 256.
  PngSpec spec{.width = 256, .height = 256, .bit_depth = 16, .color_type = PNG_COLOR_TYPE_GRAY};
  for (std::uint32_t v = 0; v < 65536; ++v) spec.samples.push_back(static_cast<std::uint16_t>(v));
  const Rgba rgba = decoded(encode(spec));
  ASSERT_EQ(rgba.size(), 65536u * 4);
  for (std::uint32_t v = 0; v < 65536; ++v) {
    const Rgba texel(rgba.begin() + 4 * v, rgba.begin() + 4 * v + 4);
    ASSERT_EQ(texel, (Rgba{rounded(v), rounded(v), rounded(v), 255})) << v;
  }
  EXPECT_EQ(rounded(0x8080), 128);  // Exactly 128/255 stays 128.
  // RGBA and grey + alpha, with a gAMA chunk that changes nothing.
  const std::string rgba16 =
      encode({.bit_depth = 16, .color_type = PNG_COLOR_TYPE_RGB_ALPHA, .samples = {0x8080, 0x0080, 0xff7f, 0x7fff}});
  EXPECT_EQ(decoded(with_chunks(rgba16, chunk("gAMA", word(100000)))),
            (Rgba{128, rounded(0x0080), rounded(0xff7f), rounded(0x7fff)}));
  EXPECT_EQ(decoded(encode({.bit_depth = 16, .color_type = PNG_COLOR_TYPE_GRAY_ALPHA, .samples = {0x1234, 0xfedc}})),
            (Rgba{rounded(0x1234), rounded(0x1234), rounded(0x1234), rounded(0xfedc)}));
}

TEST(PngKinds, GreyIsScaledToEightBitsAndCopiedToRgb) {
  const auto grey = [](int bits, std::vector<std::uint16_t> samples) {
    return decoded(encode({.width = static_cast<std::uint32_t>(samples.size()),
                           .bit_depth = bits,
                           .color_type = PNG_COLOR_TYPE_GRAY,
                           .samples = samples}));
  };
  const auto repeated = [](std::vector<std::uint8_t> codes) {
    Rgba out;
    for (const auto c : codes) out.insert(out.end(), {c, c, c, 255});
    return out;
  };
  // c * 255 / (2^bits - 1).
  EXPECT_EQ(grey(1, {0, 1}), repeated({0, 255}));
  EXPECT_EQ(grey(2, {0, 1, 2, 3}), repeated({0, 85, 170, 255}));
  EXPECT_EQ(grey(4, {0, 1, 7, 15}), repeated({0, 17, 119, 255}));
  EXPECT_EQ(grey(8, {0, 1, 128, 255}), repeated({0, 1, 128, 255}));
  EXPECT_EQ(decoded(encode({.width = 2, .color_type = PNG_COLOR_TYPE_GRAY_ALPHA, .samples = {128, 0, 7, 200}})),
            (Rgba{128, 128, 128, 0, 7, 7, 7, 200}));
}

TEST(PngKinds, PalettesAreLookedUpWithTheirTransparency) {
  const std::vector<png_color> palette{{255, 0, 0}, {0, 128, 0}, {1, 2, 3}};
  EXPECT_EQ(
      decoded(encode({.width = 3, .color_type = PNG_COLOR_TYPE_PALETTE, .palette = palette, .samples = {2, 0, 1}})),
      (Rgba{1, 2, 3, 255, 255, 0, 0, 255, 0, 128, 0, 255}));
  // tRNS for the first two entries: the third stays opaque. At 2 bits per index.
  EXPECT_EQ(decoded(encode({.width = 3,
                            .bit_depth = 2,
                            .color_type = PNG_COLOR_TYPE_PALETTE,
                            .palette = palette,
                            .palette_alpha = {0, 99},
                            .samples = {0, 1, 2}})),
            (Rgba{255, 0, 0, 0, 0, 128, 0, 99, 1, 2, 3, 255}));
}

TEST(PngKinds, ATransparentColourKeyBecomesAlphaZero) {
  png_color_16 key{};
  key.red = 1;
  key.green = 2;
  key.blue = 3;
  key.gray = 50;
  EXPECT_EQ(decoded(encode({.width = 2, .transparent = key, .samples = {1, 2, 3, 1, 2, 4}})),
            (Rgba{1, 2, 3, 0, 1, 2, 4, 255}));
  EXPECT_EQ(decoded(encode({.width = 2, .color_type = PNG_COLOR_TYPE_GRAY, .transparent = key, .samples = {50, 51}})),
            (Rgba{50, 50, 50, 0, 51, 51, 51, 255}));
  // At 16 bits the key is compared before rounding: 0x0101 and 0x0100 both round to 1.
  key.red = key.green = key.blue = 0x0101;
  EXPECT_EQ(decoded(encode({.width = 2,
                            .bit_depth = 16,
                            .transparent = key,
                            .samples = {0x0101, 0x0101, 0x0101, 0x0100, 0x0100, 0x0100}})),
            (Rgba{1, 1, 1, 0, 1, 1, 1, 255}));
}

TEST(PngKinds, InterlacedImagesReadAsTheirPixels) {
  PngSpec spec{.width = 9, .height = 7, .color_type = PNG_COLOR_TYPE_RGB_ALPHA};
  for (std::uint16_t i = 0; i < 9 * 7 * 4; ++i) spec.samples.push_back(static_cast<std::uint16_t>((i * 37) % 256));
  const Rgba plain = decoded(encode(spec));
  spec.interlace = PNG_INTERLACE_ADAM7;
  EXPECT_EQ(decoded(encode(spec)), plain);
  EXPECT_EQ(plain, Rgba(spec.samples.begin(), spec.samples.end()));
}

// A PNG of the header's size with almost no pixel data: refused from its
// header alone (decoding 4096 x 4096 16-bit RGBA would take 128 MiB).
std::string header_only(std::uint32_t width, std::uint32_t height, int bit_depth) {
  std::string ihdr = word(width) + word(height);
  ihdr += {static_cast<char>(bit_depth), PNG_COLOR_TYPE_RGB_ALPHA, 0, 0, 0};
  return "\x89PNG\r\n\x1a\n" + chunk("IHDR", ihdr) + chunk("IDAT", std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8)) +
         chunk("IEND", "");
}

TEST(PngLimits, OversizedHeadersAreRefusedBeforeDecoding) {
  struct Case {
    std::uint32_t width, height;
    std::string words;
  };
  for (const Case& c : {Case{4096, 4096, "4096x4096 pixels; allowed: at most 4194304 pixels in all"},
                        Case{2048, 2049, "2048x2049 pixels; allowed: at most 4194304 pixels in all"},
                        Case{4097, 1, "4097x1 pixels; allowed: at most 4096 pixels on a side"},
                        Case{1, 1u << 30, "pixels on a side"}}) {
    auto image = decode_png(header_only(c.width, c.height, 16), "big.png");
    ASSERT_FALSE(image.ok());
    EXPECT_EQ(image.errors()[0].id, diag::ImageOverLimit::def.id) << format(image.errors());
    EXPECT_EQ(image.errors()[0].file, "big.png");
    EXPECT_EQ(exit_status(image.errors()), 2);
    EXPECT_NE(format(image.errors()).find(c.words), std::string::npos) << format(image.errors());
  }
  // Within the limits, the same tiny data is simply too little.
  auto small = decode_png(header_only(64, 64, 16), "small.png");
  ASSERT_FALSE(small.ok());
  EXPECT_EQ(small.errors()[0].id, diag::ImageUnreadable::def.id);
}

TEST(PngLimits, DamagedFilesAreInputErrors) {
  const std::string png = encode({.width = 4, .height = 4, .samples = std::vector<std::uint16_t>(48, 9)});
  std::string bad_crc = png;
  bad_crc[29] ^= 1;  // Inside IHDR's CRC.
  for (const std::string& bytes : {png.substr(0, png.size() / 2), png.substr(0, 40), bad_crc, std::string("\x89PNG")}) {
    auto image = decode_png(bytes, "damaged.png");
    ASSERT_FALSE(image.ok());
    EXPECT_EQ(image.errors()[0].id, diag::ImageUnreadable::def.id) << format(image.errors());
    EXPECT_EQ(exit_status(image.errors()), 2);
  }
}

}  // namespace
}  // namespace phongc::image
