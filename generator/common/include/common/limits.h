#pragma once
// Every limit phongc enforces on its inputs, in one place, each with the
// reason for its value. Beyond a limit the input is refused with a located
// error (diagnostic_table.h), never an allocation failure, a hang or exit 3.
// README "Limits" states them with the cost measured at each.
#include <cstddef>
#include <cstdint>

#include "common/float_format.h"

namespace phongc {

// Files are read with these caps, never unbounded (a device file such as
// /dev/zero would otherwise be read forever). The largest scene at the light
// limits below is ~160 KB of JSON; samples at the limit ~6.5 MB.
inline constexpr std::size_t kMaxSceneFileBytes = std::size_t{1} << 20;
inline constexpr std::size_t kMaxSamplesFileBytes = std::size_t{8} << 20;

// Lights in one list, literal or {"count"} or {"values"}: every light is
// unrolled into the specialised shader, and SPIRV-Tools' optimisation grows
// faster than linearly in their number (README "Limits" has the build time
// and memory at the limit).
inline constexpr std::size_t kMaxLightsPerList = 256;

// Samples in one samples file (one probe dispatch of at most this many).
inline constexpr std::size_t kMaxSamples = 65536;

// A texture's binding in set 0. Vulkan puts no bound on binding numbers, but
// descriptor set layouts are sized by the highest one on many drivers and
// glslang refuses large ones; 31 leaves room for any scene.
inline constexpr std::uint32_t kMaxTextureBinding = 31;

// The specular exponent must be a number of the tier that computes the
// power: fp32 for fp32 and fp64 scenes (as the fp32 block holds it), half
// for fp16 (at most kBinary16.max, refused where the tier is known).
inline constexpr double kMaxShininess = kBinary32.max;

// Meshes for `phongc render`. A mesh file is read with this cap (a 64 MiB
// OBJ is some 2 million triangles). Vertices and triangles are bounded so
// the vertex buffers stay under 32 MiB and 24 MiB of host memory, and a draw
// on lavapipe under a few seconds.
inline constexpr std::size_t kMaxMeshFileBytes = std::size_t{64} << 20;
inline constexpr std::size_t kMaxMeshVertices = std::size_t{1} << 20;
inline constexpr std::size_t kMaxMeshTriangles = std::size_t{1} << 21;

// A rendered image's width and height: every covered pixel is evaluated by
// the 113-bit oracle and its bound (up to ~45 us each: lantern_row, whose
// fractional shininess takes Boost's pow, on the floor at 2048 x 2048 covers
// 731,184 pixels and took 34 s on 2 cores), and its four RGBA32F
// attachments are read back (256 MiB at 2048 x 2048).
inline constexpr std::uint32_t kMaxRenderSide = 2048;

// A texture for `phongc render --texture`: its PNG file is read with this
// cap, and each side at most 4096 texels (Vulkan's guaranteed
// maxImageDimension2D; 256 MiB as the RGBA32F texture phongc binds).
inline constexpr std::size_t kMaxTextureFileBytes = std::size_t{64} << 20;
inline constexpr std::uint32_t kMaxTextureSide = 4096;

// Vulkan's guaranteed minimum of maxUniformBufferRange: a values block no
// larger runs on every device. Builds are checked against it; runs against
// the device's own limit.
inline constexpr std::size_t kMinMaxUniformBufferRange = 16384;

}  // namespace phongc
