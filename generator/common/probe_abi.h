#pragma once
// The contract between the emitted compute probe and the Vulkan runner:
// both include this header, so neither restates the other's layout.
#include <cstdint>

namespace phongc::probe_abi {

// local_size_x of the probe; the runner dispatches ceil(count / size) groups.
inline constexpr std::uint32_t kWorkgroupSize = 64;

// Set 0. Both are std430 storage buffers.
inline constexpr std::uint32_t kSamplesBinding = 0;  // readonly: SampleRecord[count]
inline constexpr std::uint32_t kColorsBinding = 1;   // writeonly: vec4[count], rgb = FragColor, a = 1
// Uniform buffer (std140) with the scene's run-time values, for shaders built
// with values at run time (and the uber-shader); unused by fully baked ones.
// The same set and binding in the fragment shader.
inline constexpr std::uint32_t kValuesBinding = 2;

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
