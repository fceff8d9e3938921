#include "run/timestamps.h"

#include <fmt/format.h>

#include <stdexcept>

#include "run/vulkan_call.h"

namespace phongc::run_detail {

Timestamps::Timestamps(const Device& device) : device_(device) {
  if (device.timestamp_bits == 0) return;
  pool_ = vk_call("vkCreateQueryPool", [&] {
    return vk::raii::QueryPool(device.device, vk::QueryPoolCreateInfo({}, vk::QueryType::eTimestamp, 2));
  });
  mask_ = device.timestamp_bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << device.timestamp_bits) - 1;
}

void Timestamps::record_start(const vk::raii::CommandBuffer& commands) const {
  commands.resetQueryPool(*pool_, 0, 2);
  commands.writeTimestamp(vk::PipelineStageFlagBits::eTopOfPipe, *pool_, 0);
}

void Timestamps::record_end(const vk::raii::CommandBuffer& commands) const {
  commands.writeTimestamp(vk::PipelineStageFlagBits::eBottomOfPipe, *pool_, 1);
}

double Timestamps::seconds() const {
  const auto [result, ticks] = vk_call("vkGetQueryPoolResults", [&] {
    return pool_.getResults<std::uint64_t>(0, 2, 2 * sizeof(std::uint64_t), sizeof(std::uint64_t),
                                           vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
  });
  if (result != vk::Result::eSuccess) {
    throw std::runtime_error(
        fmt::format("vkGetQueryPoolResults returned {} after the work finished", vk::to_string(result)));
  }
  // Modular difference: the counter may wrap within its valid bits.
  const std::uint64_t elapsed = ((ticks[1] & mask_) - (ticks[0] & mask_)) & mask_;
  return static_cast<double>(elapsed) * device_.timestamp_period_ns * 1e-9;
}

}  // namespace phongc::run_detail
