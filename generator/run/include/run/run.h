#pragma once
// Stage 6, run: executes a compute probe (see common/probe_abi.h) on a Vulkan
// device and reads back the colours it wrote.
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/probe_abi.h"
#include "run/timing.h"
#include "scene/scene.h"

namespace phongc {

namespace run_detail {
struct Device;
}
class Renderer;

// The longest one pipeline creation, one dispatch or one draw may take
// (ProbeRunner::set_timeout, Renderer::set_timeout; `--timeout`), by
// default, at least and at most. At least a tenth of a second: a timeout
// shorter than any work abandons a device per scene.
inline constexpr std::chrono::seconds kDefaultDeviceTimeout{120};
inline constexpr std::chrono::milliseconds kMinDeviceTimeout{100};
inline constexpr std::chrono::seconds kMaxDeviceTimeout{86400};

// True once a runner or renderer in this process abandoned a device with
// work still running on it (a pipeline creation, dispatch or draw past its
// timeout, or a lost device): at the call after the failure, or when it was
// destroyed. Such a process should end with quick_exit_if_abandoned.
bool device_work_abandoned();
// Once device_work_abandoned(): flushes every C stream and ends the process
// with std::_Exit(status), since exit() runs the destructors of static
// objects (the driver's and LLVM's among them) beneath threads that still run
// that work. Otherwise returns. For the end of main(), all outputs written.
void quick_exit_if_abandoned(int status);

// What one run of a probe gave: its colours, and how long the driver took to
// create its pipeline (none for no samples: nothing is created).
struct ProbeRun {
  std::vector<std::array<double, 3>> colors;
  std::optional<PipelineCreation> pipeline_creation;
};

class ProbeRunner {
 public:
  // Creates a Vulkan instance and a logical device with one compute queue,
  // enabling every device feature a probe's SPIR-V capabilities may need
  // (Float64, Int64, Int16, Float16, Int8 arithmetic; 16- and 8-bit storage)
  // that the device offers. An empty `device_filter` picks the first physical
  // device; otherwise the first whose name contains `device_filter`. Kept open
  // for many runs: device creation is the expensive part.
  //
  // With `validation` (by default: when PHONGC_VALIDATION is 1), the Khronos
  // validation layer checks every call, with synchronisation validation and
  // best practices: an error it reports fails the open() or run() it happened
  // in, with its VUID; warnings are kept for take_validation_warnings(). A
  // missing layer is an error, never a run without it.
  static Result<std::unique_ptr<ProbeRunner>> open(const std::string& device_filter = {},
                                                   std::optional<bool> validation = std::nullopt);
  ~ProbeRunner();
  ProbeRunner(const ProbeRunner&) = delete;
  ProbeRunner& operator=(const ProbeRunner&) = delete;

  // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& device_name() const;
  // Whether the driver's shader cache on disk may answer a pipeline
  // creation, as the environment said when the device opened.
  const DriverShaderCache& driver_shader_cache() const;

  // The longest one pipeline creation or one dispatch may take
  // (kDefaultDeviceTimeout unless set; clamped to kMinDeviceTimeout ..
  // kMaxDeviceTimeout).
  // Past it the call fails with VulkanCallFailed ("... did not finish within
  // N s"), returning at once: the work may never end, so the device is
  // abandoned with everything made from it, never waited for nor destroyed
  // (its threads keep running until the process exits: see
  // device_work_abandoned). A lost device is abandoned the same way. Either
  // way the next call opens a new device like it (the same filter and
  // validation) and runs there; only when that fails does it fail with
  // RunnerBroken. So one failed scene never fails the scenes after it.
  void set_timeout(std::chrono::nanoseconds timeout);
  std::chrono::nanoseconds timeout() const;

  bool validating() const;
  // The layer's warnings (best practices, performance) since the last call.
  std::vector<std::string> take_validation_warnings();

  // Runs `spirv` (a compute shader following probe_abi) over `samples`;
  // returns one rgb colour per sample, in order. `values` is the std140 block
  // of run-time values bound at probe_abi::kValuesBinding (at most the device's
  // maxUniformBufferRange bytes); empty for fully baked probes, which then see
  // a zero-filled buffer there. `format` is how the probe writes its colours
  // (vec4 or dvec4 colors[]); either way they come back as doubles, Float32
  // ones widened exactly. A probe whose colours block plainly has the other
  // element type is refused, and so is one declaring a SPIR-V capability
  // whose device feature the device does not offer (the error names the
  // feature, the capability and the device).
  Result<std::vector<std::array<double, 3>>> run(const std::vector<std::uint32_t>& spirv,
                                                 const std::vector<Sample>& samples,
                                                 const std::vector<std::byte>& values = {},
                                                 probe_abi::ColorFormat format = probe_abi::ColorFormat::Float32);
  // The same, with the time the pipeline's creation took (each run creates
  // the probe's pipeline anew, from a new, empty VkPipelineCache).
  Result<ProbeRun> run_probe(const std::vector<std::uint32_t>& spirv, const std::vector<Sample>& samples,
                             const std::vector<std::byte>& values = {},
                             probe_abi::ColorFormat format = probe_abi::ColorFormat::Float32);

  // For benchmarks: creates the probe's compute pipeline 1 + `repeats` times
  // (checked as for run(); nothing is dispatched) and times each creation.
  // The first is given a new, empty VkPipelineCache; each repeat either the
  // cache the first filled (Filled: what an application that keeps its
  // pipeline cache sees) or a new, empty one (Empty: what the driver keeps
  // across creations by itself). Cold, as PipelineCreation's cold() says,
  // only when the stages are new to the process and driver_shader_cache() is
  // off (turn_driver_shader_caches_off).
  enum class RepeatCache { Filled, Empty };
  Result<std::vector<PipelineCreation>> time_pipeline_creations(
      const std::vector<std::uint32_t>& spirv, int repeats, RepeatCache repeat_cache,
      probe_abi::ColorFormat format = probe_abi::ColorFormat::Float32);

  using DispatchTiming = DeviceTiming;
  // For benchmarks: builds the pipeline and uploads `samples` and `values`
  // once, then runs `warmup` untimed dispatches and `repetitions` timed ones
  // (each records and submits one dispatch of all samples and waits on its
  // fence). Timed with timestamp queries around the dispatch where the compute
  // queue has them, otherwise with the host's steady clock around submit and
  // wait. The colours are not read back, but `format` sizes their buffer
  // (and is checked as for run()). Needs at least one sample, warmup >= 0 and
  // repetitions >= 1. The pipeline is created once, before the warm-up, from
  // a new, empty VkPipelineCache (its time in the result).
  Result<DispatchTiming> time_dispatches(const std::vector<std::uint32_t>& spirv, const std::vector<Sample>& samples,
                                         const std::vector<std::byte>& values, int warmup, int repetitions,
                                         probe_abi::ColorFormat format = probe_abi::ColorFormat::Float32);

 private:
  // Renderer::probe_runner() opens one on the renderer's device.
  friend class Renderer;
  static Result<std::unique_ptr<ProbeRunner>> open_on(std::shared_ptr<run_detail::Device> device);
  struct Impl;
  explicit ProbeRunner(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace phongc
