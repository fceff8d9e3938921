#pragma once
// Stage 6, run: executes a compute probe (see common/probe_abi.h) on a Vulkan
// device and reads back the colours it wrote.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "scene/scene.h"

namespace phongc {

class ProbeRunner {
 public:
  // Creates a Vulkan instance and a logical device with one compute queue.
  // An empty `device_filter` picks the first physical device; otherwise the
  // first whose name contains `device_filter`. Kept open for many runs: device
  // creation is the expensive part.
  static Result<std::unique_ptr<ProbeRunner>> open(const std::string& device_filter = {});
  ~ProbeRunner();
  ProbeRunner(const ProbeRunner&) = delete;
  ProbeRunner& operator=(const ProbeRunner&) = delete;

  // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& device_name() const;

  // Runs `spirv` (a compute shader following probe_abi) over `samples`;
  // returns one rgb colour per sample, in order.
  Result<std::vector<std::array<float, 3>>> run(const std::vector<std::uint32_t>& spirv,
                                                const std::vector<Sample>& samples);

 private:
  struct Impl;
  explicit ProbeRunner(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace phongc
