#include "image/png.h"

#include <fmt/format.h>
#include <png.h>

#include <cstdio>
#include <cstring>
#include <optional>

#include "common/checked.h"
#include "common/limits.h"
#include "common/printable.h"

namespace phongc::image {
namespace {

struct PngSink {
  std::string bytes;
  char error[200] = "";
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<PngSink*>(png_get_error_ptr(png));
  std::snprintf(sink->error, sizeof sink->error, "%s", message);
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

void on_png_write(png_structp png, png_bytep data, std::size_t length) {
  auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
  bool ok = true;
  try {
    sink->bytes.append(reinterpret_cast<const char*>(data), length);
  } catch (...) {
    ok = false;
  }
  if (!ok) png_error(png, "out of memory");
}

void on_png_flush(png_structp) {}

// The libpng calls, apart from anything with a destructor, since a libpng
// error longjmps back to the setjmp here.
bool encode(png_structp png, png_infop info, png_uint_32 width, png_uint_32 height, int type, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, width, height, 8, type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  // Fixed settings, so that the bytes depend on the pixels only.
  png_set_compression_level(png, 9);
  png_set_compression_mem_level(png, 8);
  png_set_compression_window_bits(png, 15);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_ALL_FILTERS);
  png_set_rows(png, info, rows);
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  return true;
}

}  // namespace

Result<std::string> encode_png(std::uint32_t width, std::uint32_t height, PngColor color,
                               const std::vector<std::uint8_t>& pixels) {
  const std::size_t channels = color == PngColor::Rgba ? 4 : 3;
  if (width == 0 || height == 0 || pixels.size() != std::size_t{width} * height * channels)
    return make<diag::Misuse>(fmt::format("a {}x{} PNG of {} channels needs {} bytes, not {}", width, height, channels,
                                          std::size_t{width} * height * channels, pixels.size()));
  PngSink sink;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_png_error, on_png_warning);
  if (png == nullptr) return make<diag::Misuse>("cannot start libpng's PNG writer");
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return make<diag::Misuse>("cannot start libpng's PNG writer");
  }
  png_set_write_fn(png, &sink, on_png_write, on_png_flush);
  std::vector<png_bytep> rows(height);
  for (std::uint32_t y = 0; y < height; ++y)
    rows[y] = const_cast<png_bytep>(pixels.data() + std::size_t{y} * width * channels);  // libpng only reads them.
  const bool ok =
      encode(png, info, width, height, color == PngColor::Rgba ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, rows.data());
  png_destroy_write_struct(&png, &info);
  if (!ok) return make<diag::Misuse>(fmt::format("cannot encode the PNG: {}", sink.error));
  return std::move(sink.bytes);
}

namespace {

// The bytes libpng reads, from memory.
struct PngInput {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  std::size_t at = 0;
  char error[200] = "";
};

void on_png_read_error(png_structp png, png_const_charp message) {
  auto* input = static_cast<PngInput*>(png_get_error_ptr(png));
  std::snprintf(input->error, sizeof input->error, "%s", message);
  png_longjmp(png, 1);
}

void on_png_read(png_structp png, png_bytep out, std::size_t length) {
  auto* input = static_cast<PngInput*>(png_get_io_ptr(png));
  if (length > input->size - input->at) png_error(png, "the file ends inside the PNG");
  std::memcpy(out, input->data + input->at, length);
  input->at += length;
}

// Every ancillary chunk but tRNS is skipped unread: gAMA, cHRM, sRGB, iCCP
// and sBIT among them, so no colour-space, gamma or significant-bits
// conversion can follow from them, and no compressed text or profile is
// inflated.
void ignore_ancillary_chunks(png_structp png) { png_set_keep_unknown_chunks(png, PNG_HANDLE_CHUNK_NEVER, nullptr, -1); }

struct PngHeader {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int bit_depth = 0;
  int color_type = 0;
};

// The libpng calls below hold nothing with a destructor, since a libpng
// error longjmps back to their setjmp.

// The chunks up to the image data: IHDR, PLTE, tRNS.
bool read_header(png_structp png, png_infop info, PngHeader* header) {
  if (setjmp(png_jmpbuf(png))) return false;
  ignore_ancillary_chunks(png);
  // libpng's default bound on a side (a million) would refuse in its own
  // words: let every header through to phongc's limits, which name themselves.
  png_set_user_limits(png, PNG_UINT_31_MAX, PNG_UINT_31_MAX);
  png_read_info(png, info);
  png_get_IHDR(png, info, &header->width, &header->height, &header->bit_depth, &header->color_type, nullptr, nullptr,
               nullptr);
  return true;
}

// Every kind as 8-bit RGBA (docs/rendering.md, textures): palette indices looked up,
// grey under 8 bits scaled to 8 (c * 255 / (2^bits - 1)), grey copied to
// red, green and blue, 16-bit channels rounded to 8 ((c * 255 + 32895) >>
// 16), tRNS made alpha, and 255 alpha where there is none. No gamma call is
// made, so the codes are the file's own. Sets `row_bytes` to a decoded
// row's size.
bool set_rgba8_transforms(png_structp png, png_infop info, const PngHeader* header, std::size_t* row_bytes) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_expand(png);
  png_set_scale_16(png);
  png_set_gray_to_rgb(png);
  const bool has_alpha = (header->color_type & PNG_COLOR_MASK_ALPHA) != 0 || png_get_valid(png, info, PNG_INFO_tRNS);
  if (!has_alpha) png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  *row_bytes = png_get_rowbytes(png, info);
  return true;
}

bool read_rows(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

// Frees libpng's read state however the decoding ends.
struct PngReader {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngReader() { png_destroy_read_struct(&png, &info, nullptr); }
};

// The header's size against the limits (docs/checking.md), before a pixel is decoded.
std::optional<Diagnostic> size_error(const PngHeader& header, const std::string& file) {
  const std::size_t texels = std::size_t{header.width} * header.height;
  const auto over = [&](std::string limit) {
    return make<diag::ImageOverLimit>(fmt::format("{}x{} pixels", header.width, header.height), std::move(limit))
        .in(file);
  };
  if (header.width > kMaxTextureSide || header.height > kMaxTextureSide)
    return over(fmt::format("{} pixels on a side", kMaxTextureSide));
  if (texels > kMaxTextureTexels) return over(fmt::format("{} pixels in all", kMaxTextureTexels));
  return std::nullopt;
}

}  // namespace

Result<DecodedImage> decode_png(const std::string& bytes, const std::string& file) {
  PngInput input;
  input.data = reinterpret_cast<const unsigned char*>(bytes.data());
  input.size = bytes.size();
  const auto unreadable = [&](const char* why) { return make<diag::ImageUnreadable>(printable(why)).in(file); };
  if (bytes.size() < 8 || png_sig_cmp(input.data, 0, 8) != 0) return unreadable("not a PNG (no PNG signature)");
  PngReader reader;
  reader.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &input, on_png_read_error, on_png_warning);
  if (reader.png != nullptr) reader.info = png_create_info_struct(reader.png);
  if (reader.info == nullptr) return make<diag::Misuse>("cannot start libpng's PNG reader");
  png_set_read_fn(reader.png, &input, on_png_read);
  PngHeader header;
  if (!read_header(reader.png, reader.info, &header)) return unreadable(input.error);
  if (auto error = size_error(header, file)) return *error;
  std::size_t row_bytes = 0;
  if (!set_rgba8_transforms(reader.png, reader.info, &header, &row_bytes)) return unreadable(input.error);
  const auto decoded_bytes = checked_mul(row_bytes, header.height);
  if (row_bytes != std::size_t{header.width} * 4 || !decoded_bytes || *decoded_bytes > kMaxTextureDecodedBytes)
    return make<diag::Misuse>(
        fmt::format("libpng decodes {}x{} pixels into rows of {} bytes", header.width, header.height, row_bytes));
  DecodedImage out;
  out.width = header.width;
  out.height = header.height;
  out.rgba.resize(*decoded_bytes);
  std::vector<png_bytep> rows(header.height);
  for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = out.rgba.data() + y * row_bytes;
  if (!read_rows(reader.png, rows.data())) return unreadable(input.error);
  return out;
}

}  // namespace phongc::image
