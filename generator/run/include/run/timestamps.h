#pragma once
// Private to the run stage: two GPU timestamps around recorded work, shared
// by the probe's dispatches and the renderer's draws, so both time the
// device's work the same way (and both fall back to the host's clock the
// same way on a queue without timestamps).
#include <cstdint>
#include <vulkan/vulkan_raii.hpp>

#include "run/device.h"

namespace phongc::run_detail {

class Timestamps {
 public:
  // Null (available() false) where the device's queue family has no
  // timestamps (timestampValidBits 0).
  explicit Timestamps(const Device& device);

  bool available() const { return static_cast<bool>(*pool_); }
  // Resets the pair and writes the first at the top of the pipe.
  void record_start(const vk::raii::CommandBuffer& commands) const;
  // Writes the second once every earlier command has completed.
  void record_end(const vk::raii::CommandBuffer& commands) const;
  // The seconds between the two, once the submission has finished.
  double seconds() const;

 private:
  const Device& device_;
  vk::raii::QueryPool pool_{nullptr};
  std::uint64_t mask_ = 0;  // timestampValidBits low bits set.
};

}  // namespace phongc::run_detail
