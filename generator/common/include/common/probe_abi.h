#pragma once
// The contract between the emitted compute probe and the Vulkan runner:
// both include this header, so neither restates the other's layout.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "common/shader_interface.h"

namespace phongc::probe_abi {

// local_size_x of the probe; the runner dispatches ceil(count / size) groups.
inline constexpr std::uint32_t kWorkgroupSize = 64;

// Set 0. Both are std430 storage buffers.
inline constexpr std::uint32_t kSamplesBinding = 0;  // readonly: SampleRecord[count]
inline constexpr std::uint32_t kColorsBinding = 1;   // writeonly: colours[count], see ColorFormat
// Uniform buffer (std140) with the scene's run-time values, for shaders built
// with values at run time (and the uber-shader); unused by fully baked ones.
// The same set and binding as the fragment shader's (shader_interface.h).
inline constexpr std::uint32_t kValuesBinding = shader_interface::kValuesBinding;
static_assert(shader_interface::kMaterialSet == 0, "the probe's one set is the fragment shader's set 0");

// The GLSL block names the probe declares (and the reflection reports).
inline constexpr std::string_view kSamplesBlockName = "Samples";
inline constexpr std::string_view kColorsBlockName = "Colors";
inline constexpr std::string_view kPushConstantsName = "Probe";

// What the probe writes at kColorsBinding, one element per sample, in sample
// order: rgb = FragColor, a = 1 (the runner reads rgb only).
//   Float32: `vec4 colors[]`, 16 bytes per sample. The fp32 and fp16 tiers:
//            an fp16 probe computes in float16_t but still writes vec4, since
//            buffers and stage interfaces stay 32-bit.
//   Float64: `dvec4 colors[]`, 32 bytes per sample (std430 aligns dvec4 to
//            32). The fp64 tier; needs the device's shaderFloat64.
// The samples are SampleRecords (float vec4s) in every format.
enum class ColorFormat { Float32, Float64 };

// Bytes of one colours element in `format`: 16 for Float32, 32 for Float64.
inline constexpr std::size_t color_element_bytes(ColorFormat format) {
  return format == ColorFormat::Float64 ? 4 * sizeof(double) : 4 * sizeof(float);
}
static_assert(color_element_bytes(ColorFormat::Float32) == 16 && color_element_bytes(ColorFormat::Float64) == 32);

// One sample as the probe reads it: three vec4 (w unused), so std430 and C++
// agree without padding rules.
struct SampleRecord {
  float position[4];
  float normal[4];
  float color[4];
};
static_assert(sizeof(SampleRecord) == 48);

// Push constant block at offset 0: the number of samples.
struct PushConstants {
  std::uint32_t count;
};

}  // namespace phongc::probe_abi
