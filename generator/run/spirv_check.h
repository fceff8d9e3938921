#pragma once
// Private to the run stage: checks that a SPIR-V module is a probe the runner
// can dispatch (probe_abi.h) before any of it reaches the driver. Drivers are
// not required to survive malformed SPIR-V, so this is what turns "invalid
// SPIR-V" into a diagnostic rather than a crash.
#include <cstdint>
#include <string>
#include <vector>

#include "common/diagnostic.h"

namespace phongc::run_detail {

// What the chosen device accepts, as far as the check needs to know.
struct ShaderSupport {
  std::uint32_t vulkan_version = 0;  // VK_MAKE_API_VERSION(0, major, minor, 0) the runner may use.
  bool float64 = false;              // Features enabled on the logical device.
  bool int64 = false;
  bool int16 = false;
  bool maintenance4 = false;         // Needed for the LocalSizeId execution mode.
};

struct ProbeShader {
  std::string entry_point;  // Name of the GLCompute entry point to build the pipeline from.
};

// Structural walk (header, instruction stream, entry point, local size,
// capabilities the device lacks), then SPIRV-Tools validation for the Vulkan
// version in `support`, then the descriptors: only those of the ABI's set 0
// layout (storage buffers at bindings 0 and 1, the values' uniform buffer at 2).
Result<ProbeShader> check_probe_spirv(const std::vector<std::uint32_t>& spirv, const ShaderSupport& support);

}  // namespace phongc::run_detail
