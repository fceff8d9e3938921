#include "run/memory.h"

#include <fmt/format.h>

#include <optional>
#include <stdexcept>

#include "run/vulkan_call.h"

namespace phongc::run_detail {
namespace {

// The first memory type `bits` allows that has every flag of `wanted`.
std::optional<std::uint32_t> find_memory_type(const vk::PhysicalDeviceMemoryProperties& properties, std::uint32_t bits,
                                              vk::MemoryPropertyFlags wanted) {
  for (std::uint32_t i = 0; i < properties.memoryTypeCount; ++i) {
    if ((bits & (1u << i)) && (properties.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
  }
  return std::nullopt;
}

}  // namespace

HostBuffer create_host_buffer(const vk::raii::Device& device, const vk::PhysicalDeviceMemoryProperties& properties,
                              vk::DeviceSize size, vk::BufferUsageFlags usage, vk::MemoryPropertyFlags prefer) {
  HostBuffer result;
  result.buffer = vk_call("vkCreateBuffer", [&] {
    return vk::raii::Buffer(device, vk::BufferCreateInfo({}, size, usage, vk::SharingMode::eExclusive));
  });
  const vk::MemoryRequirements requirements = result.buffer.getMemoryRequirements();
  constexpr vk::MemoryPropertyFlags kRequired =
      vk::MemoryPropertyFlagBits::eHostVisible | vk::MemoryPropertyFlagBits::eHostCoherent;
  std::optional<std::uint32_t> type = find_memory_type(properties, requirements.memoryTypeBits, kRequired | prefer);
  if (!type) type = find_memory_type(properties, requirements.memoryTypeBits, kRequired);
  if (!type) {
    throw std::runtime_error(
        fmt::format("the device has no HOST_VISIBLE | HOST_COHERENT memory type for {} buffers", vk::to_string(usage)));
  }
  result.memory = vk_call("vkAllocateMemory", [&] {
    return vk::raii::DeviceMemory(device, vk::MemoryAllocateInfo(requirements.size, *type));
  });
  vk_call("vkBindBufferMemory", [&] { result.buffer.bindMemory(*result.memory, 0); });
  result.mapped = vk_call("vkMapMemory", [&] { return result.memory.mapMemory(0, VK_WHOLE_SIZE); });
  result.size = size;
  return result;
}

DeviceImage create_device_image(const vk::raii::Device& device, const vk::PhysicalDeviceMemoryProperties& properties,
                                vk::Format format, vk::Extent2D extent, vk::ImageUsageFlags usage,
                                vk::ImageAspectFlags aspect) {
  DeviceImage result;
  result.format = format;
  const vk::ImageCreateInfo info({}, vk::ImageType::e2D, format, vk::Extent3D(extent, 1), 1, 1,
                                 vk::SampleCountFlagBits::e1, vk::ImageTiling::eOptimal, usage,
                                 vk::SharingMode::eExclusive, {}, vk::ImageLayout::eUndefined);
  result.image = vk_call("vkCreateImage", [&] { return vk::raii::Image(device, info); });
  const vk::MemoryRequirements requirements = result.image.getMemoryRequirements();
  std::optional<std::uint32_t> type =
      find_memory_type(properties, requirements.memoryTypeBits, vk::MemoryPropertyFlagBits::eDeviceLocal);
  if (!type) type = find_memory_type(properties, requirements.memoryTypeBits, {});
  if (!type)
    throw std::runtime_error(fmt::format("the device has no memory type for {} images", vk::to_string(format)));
  result.memory = vk_call("vkAllocateMemory", [&] {
    return vk::raii::DeviceMemory(device, vk::MemoryAllocateInfo(requirements.size, *type));
  });
  vk_call("vkBindImageMemory", [&] { result.image.bindMemory(*result.memory, 0); });
  result.view = vk_call("vkCreateImageView", [&] {
    return vk::raii::ImageView(device, vk::ImageViewCreateInfo({}, *result.image, vk::ImageViewType::e2D, format, {},
                                                               vk::ImageSubresourceRange(aspect, 0, 1, 0, 1)));
  });
  return result;
}

}  // namespace phongc::run_detail
