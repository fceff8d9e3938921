#pragma once
// Stage 6, run: the renderer. Draws a mesh with a vertex and a fragment
// shader through a real graphics pipeline (dynamic rendering, Vulkan 1.3)
// into R32G32B32A32_SFLOAT colour attachments and a depth attachment, and
// reads every attachment back. Sharing run/device.h with the probe runner
// (run.h): the same instance, validation, device selection and feature
// negotiation, on one queue family with graphics and compute.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/shader_interface.h"
#include "mesh/mesh.h"

namespace phongc {

// The colour texture, a combined image sampler at set 0, `binding`: texels
// in R32G32B32A32_SFLOAT, row-major, row 0 at t = 0, one mip level, sampled
// NEAREST with clamp-to-edge, so a shader receives a texel exactly as given
// (Vulkan's nearest rule: texel floor(u * width), floor(v * height), clamped).
struct RenderTexture {
  std::uint32_t binding = 0;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::array<float, 4>> texels;  // width * height.
};

struct RenderJob {
  // The vertex shader of common/shader_interface.h (attributes at locations
  // 0 and 1, and 2 with `uv`; the transform block at set 1, binding 0).
  std::vector<std::uint32_t> vertex_spirv;
  // A fragment shader writing `1 + captures` vec4 outputs, FragColor at
  // location 0 (alpha 1 where it ran), then its captures at 1, 2, ...
  std::vector<std::uint32_t> fragment_spirv;
  std::uint32_t captures = 0;
  const Mesh* mesh = nullptr;
  bool uv = false;  // Bind the mesh's uvs at location 2 (the mesh must have them).
  shader_interface::Transform transform{};
  // The std140 run-time values at set 0, binding shader_interface::kValuesBinding;
  // empty: the layout has no values block.
  std::vector<std::byte> values;
  std::optional<RenderTexture> texture;
  std::uint32_t width = 256;
  std::uint32_t height = 256;
};

struct RenderedImage {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  // attachments[0] is the colour, then each capture: width * height RGBA
  // each, row-major, row 0 at the top (Vulkan's framebuffer y points down),
  // cleared to 0 where no fragment was written.
  std::vector<std::vector<std::array<float, 4>>> attachments;
};

class Renderer {
 public:
  // As ProbeRunner::open (run.h): the first device whose name contains
  // `device_filter`, under the validation layer with `validation` (by
  // default when PHONGC_VALIDATION is 1). The device needs a queue family
  // with graphics and compute and Vulkan 1.3's dynamicRendering (render()
  // says so with RenderUnsupported otherwise).
  static Result<std::unique_ptr<Renderer>> open(const std::string& device_filter = {},
                                                std::optional<bool> validation = std::nullopt);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const std::string& device_name() const;
  bool validating() const;
  std::vector<std::string> take_validation_warnings();
  // VkPhysicalDeviceLimits::subTexelPrecisionBits: a texture coordinate
  // within 2^-bits of a texel's edge may select either neighbour.
  std::uint32_t sub_texel_precision_bits() const;

  // One draw of `job.mesh` (indexed triangles, no culling, depth test LESS,
  // no blending) into fresh attachments, then every attachment read back.
  // The modules are checked first (run/spirv_check.h: validated, their
  // capabilities' features enabled, their descriptors those of the layout
  // `job` makes).
  Result<RenderedImage> render(const RenderJob& job);

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace phongc
