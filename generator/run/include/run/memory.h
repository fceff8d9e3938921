#pragma once
// Private to the run stage: buffers the host maps and images the device
// renders to or samples, shared by the probe runner and the renderer.
#include <cstdint>
#include <utility>
#include <vulkan/vulkan_raii.hpp>

namespace phongc::run_detail {

// A buffer in HOST_VISIBLE | HOST_COHERENT memory, mapped for its lifetime.
// `memory` is declared first so the buffer is destroyed before its memory is
// freed (freeing unmaps).
struct HostBuffer {
  vk::raii::DeviceMemory memory{nullptr};
  vk::raii::Buffer buffer{nullptr};
  void* mapped = nullptr;
  vk::DeviceSize size = 0;

  HostBuffer() = default;
  HostBuffer(HostBuffer&&) = default;
  // Memberwise assignment would free the old memory while the old buffer is
  // still bound to it; release the buffer first.
  HostBuffer& operator=(HostBuffer&& other) noexcept {
    buffer = std::move(other.buffer);
    memory = std::move(other.memory);
    mapped = std::exchange(other.mapped, nullptr);
    size = std::exchange(other.size, 0);
    return *this;
  }
};

// `prefer` (e.g. HOST_CACHED for a buffer the host reads back) is taken when a
// memory type has it, and skipped otherwise. Throws VulkanFailure or
// std::runtime_error (no host-visible memory type).
HostBuffer create_host_buffer(const vk::raii::Device& device, const vk::PhysicalDeviceMemoryProperties& properties,
                              vk::DeviceSize size, vk::BufferUsageFlags usage, vk::MemoryPropertyFlags prefer = {});

// A 2D image with one mip level and one layer, optimal tiling, in memory
// of any type its requirements allow (DEVICE_LOCAL preferred), with a view of
// the whole image. Declared in creation order so the view goes first, then
// the image, then its memory.
struct DeviceImage {
  vk::raii::DeviceMemory memory{nullptr};
  vk::raii::Image image{nullptr};
  vk::raii::ImageView view{nullptr};
  vk::Format format = vk::Format::eUndefined;

  DeviceImage() = default;
  DeviceImage(DeviceImage&&) = default;
  DeviceImage& operator=(DeviceImage&& other) noexcept {
    view = std::move(other.view);
    image = std::move(other.image);
    memory = std::move(other.memory);
    format = other.format;
    return *this;
  }
};

DeviceImage create_device_image(const vk::raii::Device& device, const vk::PhysicalDeviceMemoryProperties& properties,
                                vk::Format format, vk::Extent2D extent, vk::ImageUsageFlags usage,
                                vk::ImageAspectFlags aspect);

}  // namespace phongc::run_detail
