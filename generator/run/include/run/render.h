#pragma once
// Stage 6, run: the renderer. Draws a mesh with a vertex and a fragment
// shader through a real graphics pipeline (dynamic rendering, Vulkan 1.3)
// into R32G32B32A32_SFLOAT colour attachments and a depth attachment, and
// reads every attachment back. Sharing run/device.h with the probe runner
// (run.h): the same instance, validation, device selection and feature
// negotiation, on one queue family with graphics and compute.
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/shader_interface.h"
#include "mesh/mesh.h"
#include "run/run.h"
#include "run/timing.h"

namespace phongc {

// How the sampler filters the texture (magnification and minification; one
// mip level, so no mipmapping).
enum class TextureFilter {
  // Vulkan's nearest rule: texel floor(u * width), floor(v * height),
  // clamped: the shader receives a texel exactly as given.
  Nearest,
  // Bilinear: the four texels around (u * width - 1/2, v * height - 1/2),
  // clamped, weighted by the fractions, which the device quantises to
  // subTexelPrecisionBits. Needs R32G32B32A32_SFLOAT to offer
  // SAMPLED_IMAGE_FILTER_LINEAR (optional in Vulkan; lavapipe does).
  Linear,
};

// The colour texture, a combined image sampler at set 0, `binding`: texels
// in R32G32B32A32_SFLOAT, row-major, row 0 at t = 0, one mip level, sampled
// with `filter` and clamp-to-edge.
struct RenderTexture {
  std::uint32_t binding = 0;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::array<float, 4>> texels;  // width * height.
  TextureFilter filter = TextureFilter::Nearest;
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
  // The draw's graphics pipeline (both stages), created from a new, empty
  // VkPipelineCache.
  PipelineCreation pipeline_creation;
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
  // As ProbeRunner::driver_shader_cache (run.h).
  const DriverShaderCache& driver_shader_cache() const;
  // As ProbeRunner::set_timeout (run.h), for one pipeline creation or one
  // submission (a draw with its uploads and read-backs): past it the call
  // fails, the device is abandoned, and the next call runs on a new one.
  void set_timeout(std::chrono::nanoseconds timeout);
  std::chrono::nanoseconds timeout() const;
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

  // For benchmarks: prepares `job` once (modules, pipeline, buffers,
  // attachments, the texture uploaded), then records and submits `warmup`
  // untimed draws and `repetitions` timed ones, each waited on its fence;
  // nothing is read back. Timed with timestamps around the draw (its
  // barriers and the render pass's clears included) where the queue has
  // them, else the host's clock around submit and wait: the frame's time on
  // the device, without pipeline creation (which the result gives apart).
  // Needs warmup >= 0, repetitions >= 1.
  Result<DeviceTiming> time_draws(const RenderJob& job, int warmup, int repetitions);

  // A probe runner on this renderer's Vulkan instance and device (`check`
  // runs the probe and the renders on one device: one start-up, one
  // validation log, whose warnings either object takes), with this
  // renderer's timeout. Either may be destroyed first. When a failure breaks
  // their device, each goes on on a new device of its own.
  Result<std::unique_ptr<ProbeRunner>> probe_runner();

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace phongc
