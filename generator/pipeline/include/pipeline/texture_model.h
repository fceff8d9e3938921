#pragma once
// What Vulkan's sampler may return, as the specification leaves it to the
// device (its sub-texel precision, the filter's own arithmetic): the texels
// the nearest rule may select and the range the linear filter may return,
// beside the textures a render binds. The counterpart, for the shader's
// arithmetic, of the bound's precision table (bound/precision.h).
#include <array>
#include <cstdint>
#include <vector>

#include "run/render.h"

namespace phongc {

// The texture bound where the shader samples one: 8 x 8 texels, each a
// distinct colour exactly representable in fp16 and fp32: texel (i, j) is
// ((i + 1) / 8, (j + 1) / 8, 1 or 1/4 in a checkerboard, 1).
RenderTexture checkerboard_texture(std::uint32_t binding);

// An 8-bit RGBA image (rows from the top: row 0 at v = 0) as the texture:
// each channel c becomes the float nearest c / 255, as a UNORM texture
// would read it (no sRGB decoding), and is bound as RGBA32F, so the shader
// receives exactly the values the reference is given.
RenderTexture texture_from_rgba8(std::uint32_t width, std::uint32_t height, const std::vector<std::uint8_t>& rgba);

// The texels Vulkan's nearest rule may select for `uv`: i = floor(u * width),
// j = floor(v * height), each clamped to the texture (clamp-to-edge). Where
// u * width (or v * height) lies within 2^-sub_texel_bits of an inner texel
// edge, the device's rounding of the coordinate may select either
// neighbour: both are returned (up to four in a corner), the first the
// exact rule's.
std::vector<std::array<std::uint32_t, 2>> nearest_texels(const RenderTexture& texture, std::array<float, 2> uv,
                                                         std::uint32_t sub_texel_bits);

// The colours Vulkan's linear filter may return for `uv`, per channel: the
// bilinear value at (u * width - 1/2, v * height - 1/2) (texels clamped to
// the edge) wherever the device's quantisation puts the coordinate, i.e.
// anywhere within 2^-sub_texel_bits of a texel (plus the fp32 rounding of
// u * width), over which the piecewise bilinear value is extreme at the
// corners of that box and where it crosses texel centres; widened by 4 fp32
// ulps of the largest of those texels for the filter's own arithmetic,
// which Vulkan leaves to the implementation. `low` is rounded down and
// `high` up to floats, so the exact range lies inside.
struct TexelRange {
  std::array<float, 3> low{}, high{};
};
TexelRange linear_texel_range(const RenderTexture& texture, std::array<float, 2> uv, std::uint32_t sub_texel_bits);

}  // namespace phongc
