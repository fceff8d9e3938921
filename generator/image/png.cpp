#include "image/png.h"

#include <fmt/format.h>
#include <png.h>

#include <cstdio>

#include "common/limits.h"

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
  const bool ok = encode(png, info, width, height, color == PngColor::Rgba ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB,
                         rows.data());
  png_destroy_write_struct(&png, &info);
  if (!ok) return make<diag::Misuse>(fmt::format("cannot encode the PNG: {}", sink.error));
  return std::move(sink.bytes);
}

Result<DecodedImage> decode_png(const std::string& bytes, const std::string& file) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) {
    const std::string why = image.message[0] != 0 ? image.message : "not a PNG";
    png_image_free(&image);
    return make<diag::ImageUnreadable>(why).in(file);
  }
  if (image.width > kMaxTextureSide || image.height > kMaxTextureSide) {
    const std::string why = fmt::format("it is {}x{} pixels, larger than {}x{}", image.width, image.height,
                                        kMaxTextureSide, kMaxTextureSide);
    png_image_free(&image);
    return make<diag::ImageUnreadable>(why).in(file);
  }
  image.format = PNG_FORMAT_RGBA;
  DecodedImage out;
  out.width = image.width;
  out.height = image.height;
  out.rgba.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr)) {
    const std::string why = image.message;
    png_image_free(&image);
    return make<diag::ImageUnreadable>(why).in(file);
  }
  return out;
}

}  // namespace phongc::image
