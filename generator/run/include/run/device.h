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
#include <memory>
#include <optional>
#include <string>
#include <vulkan/vulkan_raii.hpp>

#include "common/diagnostic.h"
#include "run/spirv_check.h"
#include "run/validation.h"

namespace phongc::run_detail {

enum class QueueUse {
  Compute,             // The probe.
  GraphicsAndCompute,  // The renderer; also enables dynamicRendering where the device offers it.
};

// Members are declared in creation order; C++ destroys them in reverse, which
// is the order Vulkan needs (the device before the instance, the instance
// before the loader). Whatever a runner creates from `device` must be
// destroyed before the Device is: hold the Device first, and call
// wait_idle() in the runner's destructor.
struct Device {
  vk::raii::Context context;  // Loads libvulkan; throws if it is missing.
  // With validation: what the layer reports (the messenger's user data, so
  // it is created before and outlives the instance).
  std::unique_ptr<ValidationLog> validation;
  vk::raii::Instance instance{nullptr};
  vk::raii::DebugUtilsMessengerEXT messenger{nullptr};
  std::uint32_t api_version = 0;  // What the instance asked for.
  vk::raii::PhysicalDevice physical_device{nullptr};
  std::string name;               // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  vk::PhysicalDeviceLimits limits;
  vk::PhysicalDeviceMemoryProperties memory_properties;
  ShaderSupport shader_support;   // What spirv_check checks modules against.
  bool dynamic_rendering = false;  // Enabled (QueueUse::GraphicsAndCompute on a device offering it).
  std::uint32_t queue_family = 0;
  std::uint32_t timestamp_bits = 0;  // The family's timestampValidBits; 0: no timestamps.
  double timestamp_period_ns = 0;

  vk::raii::Device device{nullptr};
  vk::raii::Queue queue{nullptr};
  vk::raii::CommandPool command_pool{nullptr};
  vk::raii::CommandBuffer command_buffer{nullptr};
  vk::raii::Fence fence{nullptr};

  // Set when the device can no longer be trusted (lost, or work that never
  // finished): later calls fail with this instead of touching it.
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

// Opens a device: the first physical device whose name contains `filter`
// (any, when empty). With `validation` (by default: when PHONGC_VALIDATION is
// 1) under the Khronos layer; a missing layer is an error. Errors are device
// diagnostics: NoVulkanLoader, ValidationUnavailable, NoDevice (no driver, no
// match: the message lists the devices; no queue family for `use`), or the
// layer's ValidationError.
Result<std::unique_ptr<Device>> open_device(const std::string& filter, std::optional<bool> validation, QueueUse use);

}  // namespace phongc::run_detail
