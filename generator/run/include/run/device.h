#pragma once
// Private to the run stage: opening a Vulkan device, shared by the probe
// runner (run.h) and the renderer (render.h). The instance (Vulkan 1.1 at
// least, up to 1.3; the validation layer when asked for), the first physical
// device whose name contains a filter, one queue family that has every queue
// capability the caller needs (a device with graphics always has a family
// with graphics and compute), the device features a shader's SPIR-V
// capabilities may need, negotiated against what the device offers, and one
// command buffer with its fence.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

#include "common/diagnostic.h"
#include "common/limits.h"
#include "run/spirv_check.h"
#include "run/timing.h"
#include "run/validation.h"
#include "run/vulkan_call.h"

namespace phongc::run_detail {

enum class QueueUse {
  Compute,             // The probe.
  GraphicsAndCompute,  // The renderer; also enables dynamicRendering where the device offers it.
};

// Members are declared in creation order; C++ destroys them in reverse, which
// is the order Vulkan needs (the device before the instance, the instance
// before the loader). Whatever a runner creates from `device` must be
// destroyed before the Device is: hold the Device first, and call
// wait_idle() in the runner's destructor. A broken device is never destroyed
// (retire(), below).
struct Device {
  vk::raii::Context context;  // Loads libvulkan; throws if it is missing.
  // With validation: what the layer reports (the messenger's user data, so
  // it is created before and outlives the instance).
  std::unique_ptr<ValidationLog> validation;
  vk::raii::Instance instance{nullptr};
  vk::raii::DebugUtilsMessengerEXT messenger{nullptr};
  std::uint32_t api_version = 0;  // What the instance asked for.
  vk::raii::PhysicalDevice physical_device{nullptr};
  std::string name;  // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  vk::PhysicalDeviceLimits limits;
  vk::PhysicalDeviceMemoryProperties memory_properties;
  ShaderSupport shader_support;    // What spirv_check checks modules against.
  bool dynamic_rendering = false;  // Enabled (QueueUse::GraphicsAndCompute on a device offering it).
  std::uint32_t queue_family = 0;
  std::uint32_t timestamp_bits = 0;  // The family's timestampValidBits; 0: no timestamps.
  double timestamp_period_ns = 0;
  DriverShaderCache shader_cache;  // From the driver's identity and this process's environment.

  vk::raii::Device device{nullptr};
  vk::raii::Queue queue{nullptr};
  vk::raii::CommandPool command_pool{nullptr};
  vk::raii::CommandBuffer command_buffer{nullptr};
  vk::raii::Fence fence{nullptr};

  // What open_device() was given, so a runner can open one like it in its
  // place when this one breaks.
  std::string filter;
  std::optional<bool> validation_requested;
  QueueUse use = QueueUse::Compute;

  // Set when the device can no longer be trusted (lost, or work that never
  // finished): the next call replaces it instead of touching it
  // (replace_if_broken), and neither it nor anything made from it is
  // destroyed (retire()).
  std::optional<std::string> broken;

  ~Device() { wait_idle(); }
  // Waits for the queue to drain; a lost device is idle enough.
  void wait_idle() noexcept;

  // Resets and begins `command_buffer` for one submission.
  void begin_commands();
  // Ends `command_buffer`, submits it and waits on the fence for at most
  // `timeout`. Returns the wait's result (eSuccess, or eTimeout with the work
  // still running) and the host time from submit to the end of the wait.
  struct Waited {
    vk::Result result;
    std::chrono::duration<double> host;
  };
  Waited submit_and_wait(std::chrono::nanoseconds timeout);
};

// Keeps `owner` alive, never destroyed, until the process ends. Work that
// never finished may still run on a broken device and use any object made
// from it: destroying one frees memory under that work, and destroying the
// device (or vkDeviceWaitIdle) waits for work that may never end. So a
// broken device and everything made from it are leaked on purpose.
void abandon(std::shared_ptr<void> owner);
// Whether anything was abandoned in this process.
bool abandoned_any();
// The broken devices this process has seen, `d` (which is broken) counted.
std::size_t broken_devices_with(const Device& d);
// RunnerBroken: `broken` is one of kMaxAbandonedDevices abandoned in this
// process, after which none is replaced.
Diagnostic too_many_abandoned(const Device& broken);

// Destroys a runner's state `impl` (whose `d` is its Device), or abandons it
// when the device is broken.
template <class Impl>
void retire(std::unique_ptr<Impl>& impl) {
  if (impl && impl->d->broken) abandon(std::shared_ptr<Impl>(std::move(impl)));
  impl.reset();
}

// "did not finish within 1.5 s on \"llvmpipe ...\""
std::string not_finished(const Device& d, std::chrono::nanoseconds timeout);

// A pipeline and how long its one vkCreate*Pipelines call took (time_creation).
struct TimedPipeline {
  vk::raii::Pipeline pipeline{nullptr};
  double seconds = 0;
};
// Calls `create` (one vkCreate*Pipelines call, named `entry_point` if it
// fails) between two readings of the steady clock.
template <class Create>
TimedPipeline time_creation(const char* entry_point, Create&& create) {
  const auto start = std::chrono::steady_clock::now();
  vk::raii::Pipeline pipeline = vk_call(entry_point, std::forward<Create>(create));
  return {std::move(pipeline), std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

// Identifies a pipeline's stages for PipelineCreation::first_in_process:
// each stage's entry point and SPIR-V, in order.
struct PipelineStage {
  const std::vector<std::uint32_t>* spirv;
  const std::string* entry_point;
};
std::size_t stages_key(const std::vector<PipelineStage>& stages);

// What a pipeline creation is given: a pipeline cache shared with the
// creation's thread (which may outlive the caller), for repeats that reuse
// what an earlier creation stored in it. Null: a new, empty one.
using SharedPipelineCache = std::shared_ptr<vk::raii::PipelineCache>;
SharedPipelineCache new_pipeline_cache(const Device& d);

struct CreatedPipeline {
  vk::raii::Pipeline pipeline{nullptr};
  PipelineCreation creation;
};

// Creates a pipeline with `create` on a thread of its own and waits at most
// `timeout` for it: vkCreate*Pipelines cannot be interrupted, and a driver may
// compile a large shader for longer than any dispatch takes. `create` gets
// `cache` (a new, empty one when null) and times its vkCreate*Pipelines call
// (time_creation). In time: the pipeline and that time, with whether a
// pipeline of `key` (stages_key) was created in this process before (or what
// `create` threw). Late: `d` is marked broken with a message naming `what`,
// the thread is left to finish on its own (what it creates is never
// destroyed: the device is abandoned) and that message is thrown. `create`
// must own everything it reads: the caller may be gone when it runs.
using CreatePipeline = std::function<TimedPipeline(const vk::raii::Device&, const vk::raii::PipelineCache&)>;
CreatedPipeline create_pipeline_within(const std::shared_ptr<Device>& d, std::chrono::nanoseconds timeout,
                                       const std::string& what, std::size_t key, CreatePipeline create,
                                       SharedPipelineCache cache = nullptr);

// Opens a device: the first physical device whose name contains `filter`
// (any, when empty). With `validation` (by default: when PHONGC_VALIDATION is
// 1) under the Khronos layer; a missing layer is an error. Errors are device
// diagnostics: NoVulkanLoader, ValidationUnavailable, NoDevice (no driver, no
// match: the message lists the devices; no queue family for `use`), or the
// layer's ValidationError.
Result<std::unique_ptr<Device>> open_device(const std::string& filter, std::optional<bool> validation, QueueUse use);

// A device opened as `broken` was, to take its place.
Result<std::unique_ptr<Device>> reopen_device(const Device& broken);
// RunnerBroken: why `broken` broke, and `why` no device could take its place.
Diagnostic unrecoverable(const Device& broken, const std::vector<Diagnostic>& why);

// A runner's state `impl` (its `d`, `broken` and `timeout`; Impl::open(device)
// makes one) after a failure that broke its device: replaced by one on a new
// device like it, with the same timeout, the old one retired. A diagnostic
// when no new device opens (`impl` is then kept, for the next call to try),
// or when this process already broke kMaxAbandonedDevices.
template <class Impl>
std::optional<Diagnostic> replace_if_broken(std::unique_ptr<Impl>& impl) {
  if (!impl->broken) return std::nullopt;
  if (broken_devices_with(*impl->d) >= kMaxAbandonedDevices) return too_many_abandoned(*impl->d);
  auto device = reopen_device(*impl->d);
  if (!device) return unrecoverable(*impl->d, device.errors());
  auto fresh = Impl::open(std::move(*device));
  if (!fresh) return unrecoverable(*impl->d, fresh.errors());
  (*fresh)->timeout = impl->timeout;
  retire(impl);
  impl = std::move(*fresh);
  return std::nullopt;
}

// `timeout` within what set_timeout takes: kMinDeviceTimeout to
// kMaxDeviceTimeout (run.h).
std::chrono::nanoseconds clamp_timeout(std::chrono::nanoseconds timeout);

}  // namespace phongc::run_detail
