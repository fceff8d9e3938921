#pragma once
// The run stage's own check (the runners call it; tests exercise it): that a SPIR-V module is a probe the runner
// can dispatch (probe_abi.h), or a vertex or fragment shader the renderer can
// bind (render.h), before any of it reaches the driver. Drivers are
// not required to survive malformed SPIR-V, so this is what turns "invalid
// SPIR-V" into a diagnostic rather than a crash.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/probe_abi.h"
#include "spirv/capabilities.h"

namespace phongc::run_detail {

// The device features SPIR-V capabilities depend on, and their names: the
// table the reflection JSON reads too (spirv/capabilities.h).
using spirv::Feature;
using spirv::feature_name;
using spirv::kFeatureCount;

// Whether the device has a feature, and whether the runner turned it on when
// it created the logical device (it turns on every one the device has).
struct FeatureState {
  bool offered = false;
  bool enabled = false;
};

// What the chosen device accepts, as far as the check needs to know.
struct ShaderSupport {
  std::string device_name;                             // For messages, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::uint32_t vulkan_version = 0;                    // VK_MAKE_API_VERSION(0, major, minor, 0) the runner may use.
  std::array<FeatureState, kFeatureCount> features{};  // Indexed by Feature.
  bool maintenance4 = false;                           // Needed for the LocalSizeId execution mode.

  FeatureState& operator[](Feature f) { return features[static_cast<std::size_t>(f)]; }
  const FeatureState& operator[](Feature f) const { return features[static_cast<std::size_t>(f)]; }
};

struct ProbeShader {
  std::string entry_point;                  // Name of the GLCompute entry point to build the pipeline from.
  std::vector<std::uint32_t> capabilities;  // Every OpCapability operand, in module order.
};

struct GraphicsShader {
  std::string entry_point;  // Name of the Vertex or Fragment entry point.
  std::vector<std::uint32_t> capabilities;
};

enum class DescriptorKind { StorageBuffer, UniformBuffer, CombinedImageSampler, Other };

// One binding of a renderer's descriptor set layouts.
struct LayoutDescriptor {
  std::uint32_t set = 0;
  std::uint32_t binding = 0;
  DescriptorKind kind = DescriptorKind::UniformBuffer;
};

enum class GraphicsStage { Vertex, Fragment };

// The module read (spirv/module.h: header, instruction stream), the entry
// point and local size, SPIRV-Tools validation for the Vulkan version in `support`, the device
// features the declared capabilities need (offered and enabled), then the
// descriptors: only those of the ABI's set 0 layout (storage buffers at
// bindings 0 and 1, the values' uniform buffer at 2), with the colours' element
// type matching `format` where the module makes it plain (vec4 vs dvec4).
Result<ProbeShader> check_probe_spirv(const std::vector<std::uint32_t>& spirv, const ShaderSupport& support,
                                      probe_abi::ColorFormat format = probe_abi::ColorFormat::Float32);

// The same checks for a graphics stage: the module read,
// SPIRV-Tools validation, a Vertex or Fragment entry point ("main" when there
// are several), the capabilities' features, and every descriptor one of
// `layout`'s, of its kind, one descriptor each. Refusals are
// GraphicsSpirvInvalid (or MissingFeature).
Result<GraphicsShader> check_graphics_spirv(const std::vector<std::uint32_t>& spirv, const ShaderSupport& support,
                                            GraphicsStage stage, const std::vector<LayoutDescriptor>& layout);

}  // namespace phongc::run_detail
