#include "run/run.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <exception>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vulkan/vulkan_raii.hpp>

#include "common/probe_abi.h"
#include "run/keep_loaded.h"
#include "run/spirv_check.h"
#include "run/validation.h"

namespace phongc {
namespace {

using probe_abi::ColorFormat;
using probe_abi::kWorkgroupSize;
using probe_abi::PushConstants;
using probe_abi::SampleRecord;

// A probe is a few hundred ALU ops per sample; even millions of samples on
// lavapipe finish in seconds. A wait this long means the shader never returns.
constexpr std::uint64_t kFenceTimeoutNs = 120ull * 1000 * 1000 * 1000;

// The colours buffer is filled with this before each dispatch, so a probe that
// skips samples is reported instead of returning the previous run's colours.
// A quiet NaN with a payload no arithmetic produces: one per component, of the
// format's width (ColorFormat::Float32, ColorFormat::Float64).
constexpr std::uint32_t kUnwrittenBits = 0x7fc0dead;
constexpr std::uint64_t kUnwrittenBits64 = 0x7ff800000000deadull;

// The buffer limits that bound the samples of one dispatch are those of the
// samples buffer: a colours element is never larger than a SampleRecord.
static_assert(sizeof(SampleRecord) >= probe_abi::color_element_bytes(ColorFormat::Float64));

// Bytes of the zero-filled uniform buffer bound at kValuesBinding before any
// values are uploaded (every device takes at least 16384).
constexpr vk::DeviceSize kMinValuesBytes = 256;

constexpr const char* kNoDevice = "no Vulkan device found; install mesa-vulkan-drivers for lavapipe";

// A failed Vulkan call, already worded for the user ("vkCreateDevice failed:
// ErrorInitializationFailed"). Thrown inside the runner, caught at the API
// boundary and turned into a diagnostic.
struct VulkanFailure : std::runtime_error {
  VulkanFailure(std::string message, vk::Result result) : std::runtime_error(std::move(message)), result(result) {}
  vk::Result result;
};

vk::Result result_of(const vk::SystemError& e) { return static_cast<vk::Result>(e.code().value()); }

// Runs `f`, naming the Vulkan entry point if Vulkan-Hpp throws.
template <class F>
decltype(auto) vk_call(std::string_view name, F&& f) {
  try {
    return std::forward<F>(f)();
  } catch (const vk::SystemError& e) {
    throw VulkanFailure(fmt::format("{} failed: {}", name, vk::to_string(result_of(e))), result_of(e));
  }
}

std::string version_text(std::uint32_t version) {
  return fmt::format("{}.{}", VK_API_VERSION_MAJOR(version), VK_API_VERSION_MINOR(version));
}

bool has_extension(const std::vector<vk::ExtensionProperties>& extensions, const char* name) {
  return std::any_of(extensions.begin(), extensions.end(),
                     [name](const vk::ExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

// A buffer in HOST_VISIBLE | HOST_COHERENT memory, mapped for its lifetime.
// `memory` is declared first so the buffer is destroyed before its memory is
// freed (freeing unmaps).
struct HostBuffer {
  vk::raii::DeviceMemory memory{nullptr};
  vk::raii::Buffer buffer{nullptr};
  void* mapped = nullptr;

  HostBuffer() = default;
  HostBuffer(HostBuffer&&) = default;
  // Memberwise assignment would free the old memory while the old buffer is
  // still bound to it; release the buffer first.
  HostBuffer& operator=(HostBuffer&& other) noexcept {
    buffer = std::move(other.buffer);
    memory = std::move(other.memory);
    mapped = std::exchange(other.mapped, nullptr);
    return *this;
  }
};

// `prefer` (e.g. HOST_CACHED for a buffer the host reads back) is taken when a
// memory type has it, and skipped otherwise.
HostBuffer create_host_buffer(const vk::raii::Device& device, const vk::PhysicalDeviceMemoryProperties& properties,
                              vk::DeviceSize size, vk::BufferUsageFlags usage, vk::MemoryPropertyFlags prefer = {}) {
  HostBuffer result;
  result.buffer = vk_call("vkCreateBuffer", [&] {
    return vk::raii::Buffer(device, vk::BufferCreateInfo({}, size, usage, vk::SharingMode::eExclusive));
  });
  const vk::MemoryRequirements requirements = result.buffer.getMemoryRequirements();
  constexpr vk::MemoryPropertyFlags kRequired =
      vk::MemoryPropertyFlagBits::eHostVisible | vk::MemoryPropertyFlagBits::eHostCoherent;
  const auto find_type = [&](vk::MemoryPropertyFlags wanted) -> std::optional<std::uint32_t> {
    for (std::uint32_t i = 0; i < properties.memoryTypeCount; ++i) {
      if ((requirements.memoryTypeBits & (1u << i)) && (properties.memoryTypes[i].propertyFlags & wanted) == wanted) {
        return i;
      }
    }
    return std::nullopt;
  };
  std::optional<std::uint32_t> type = find_type(kRequired | prefer);
  if (!type) type = find_type(kRequired);
  if (!type) {
    throw std::runtime_error(fmt::format("the device has no HOST_VISIBLE | HOST_COHERENT memory type for {} buffers",
                                         vk::to_string(usage)));
  }
  result.memory = vk_call("vkAllocateMemory", [&] {
    return vk::raii::DeviceMemory(device, vk::MemoryAllocateInfo(requirements.size, *type));
  });
  vk_call("vkBindBufferMemory", [&] { result.buffer.bindMemory(*result.memory, 0); });
  result.mapped = vk_call("vkMapMemory", [&] { return result.memory.mapMemory(0, VK_WHOLE_SIZE); });
  return result;
}

// A pipeline built for one probe, with its inputs uploaded: what one or more
// dispatches need. Declared in creation order, so the pipeline goes first.
struct PreparedProbe {
  vk::raii::ShaderModule module{nullptr};
  vk::raii::Pipeline pipeline{nullptr};
  std::uint32_t count = 0;
};

}  // namespace

// Members are declared in creation order; C++ destroys them in reverse, which
// is the order Vulkan needs (buffers and sets before the device, the device
// before the instance, the instance before the loader).
struct ProbeRunner::Impl {
  vk::raii::Context context;  // Loads libvulkan; throws if it is missing.
  // With validation: what the layer reports (the messenger's user data, so
  // it is created before and outlives the instance).
  std::unique_ptr<run_detail::ValidationLog> validation;
  vk::raii::Instance instance{nullptr};
  vk::raii::DebugUtilsMessengerEXT messenger{nullptr};
  vk::raii::PhysicalDevice physical_device{nullptr};
  std::string device_name;
  vk::PhysicalDeviceLimits limits;
  vk::PhysicalDeviceMemoryProperties memory_properties;
  run_detail::ShaderSupport shader_support;
  std::uint32_t queue_family = 0;

  vk::raii::Device device{nullptr};
  vk::raii::Queue queue{nullptr};
  vk::raii::CommandPool command_pool{nullptr};
  vk::raii::CommandBuffer command_buffer{nullptr};
  vk::raii::Fence fence{nullptr};
  // Two timestamps around the dispatch; null where the queue has none.
  vk::raii::QueryPool timestamps{nullptr};
  std::uint64_t timestamp_mask = 0;  // timestampValidBits low bits set.
  double timestamp_period_ns = 0;
  vk::raii::DescriptorSetLayout set_layout{nullptr};
  vk::raii::PipelineLayout pipeline_layout{nullptr};
  vk::raii::DescriptorPool descriptor_pool{nullptr};
  vk::raii::DescriptorSet descriptor_set{nullptr};

  // Grown on demand: `capacity` samples fit in both, the colours at
  // `color_element` bytes each (the widest ColorFormat run so far).
  HostBuffer samples_buffer;
  HostBuffer colors_buffer;
  std::uint32_t capacity = 0;
  vk::DeviceSize color_element = 0;
  // The std140 run-time values at kValuesBinding, `values_capacity` bytes;
  // always bound, zero past the values last uploaded.
  HostBuffer values_buffer;
  vk::DeviceSize values_capacity = 0;

  // Set when the device can no longer be trusted (lost, or a dispatch that
  // never finished): later runs fail with this instead of touching it.
  std::optional<std::string> broken;
  // The pipeline of a dispatch that timed out: still in use by the device, so
  // it lives until the device is idle (in the destructor).
  std::vector<vk::raii::Pipeline> in_flight_pipelines;
  std::vector<vk::raii::ShaderModule> in_flight_modules;

  ~Impl() {
    // Nothing may be destroyed while the device still uses it.
    if (*device) {
      try {
        device.waitIdle();
      } catch (...) {  // NOLINT: a lost device is idle enough.
      }
    }
  }

  void open(const std::string& filter, const std::optional<run_detail::ValidationSetup>& validation_setup);
  void ensure_capacity(std::uint32_t count, ColorFormat format);
  void upload_values(const std::vector<std::byte>& values);
  // Checks what a dispatch of `spirv` over `samples` with `values` needs.
  Result<run_detail::ProbeShader> check(const std::vector<std::uint32_t>& spirv, const std::vector<Sample>& samples,
                                        const std::vector<std::byte>& values, ColorFormat format) const;
  // Uploads samples and values and builds the pipeline; with `preset_colors`
  // the colours are set to "unwritten" first, for a read-back to check.
  PreparedProbe prepare(const std::vector<std::uint32_t>& spirv, const run_detail::ProbeShader& shader,
                        const std::vector<Sample>& samples, const std::vector<std::byte>& values, ColorFormat format,
                        bool preset_colors);
  // Records, submits and waits for one dispatch of all of `probe`'s samples.
  // With `timed`, returns how long it took: from timestamps where the queue
  // has them, otherwise host time around submit and wait.
  std::optional<double> dispatch(PreparedProbe& probe, bool timed);
  std::vector<std::array<double, 3>> read_colors(std::uint32_t count, ColorFormat format) const;
};

void ProbeRunner::Impl::open(const std::string& filter,
                             const std::optional<run_detail::ValidationSetup>& validation_setup) {
  // Instance: Vulkan 1.1 at least, up to what the loader and these headers know.
  if (context.getDispatcher()->vkEnumerateInstanceVersion == nullptr) {
    throw std::runtime_error("the Vulkan loader only supports Vulkan 1.0; phongc needs a 1.1 loader");
  }
  const std::uint32_t loader_version = vk_call("vkEnumerateInstanceVersion", [&] {
    return context.enumerateInstanceVersion();
  });
  if (loader_version < VK_API_VERSION_1_1) {
    throw std::runtime_error(fmt::format("the Vulkan loader supports Vulkan {}; phongc needs 1.1",
                                         version_text(loader_version)));
  }
  const std::uint32_t api_version =
      std::min(VK_MAKE_API_VERSION(0, VK_API_VERSION_MAJOR(loader_version), VK_API_VERSION_MINOR(loader_version), 0),
               VK_API_VERSION_1_3);

  // Portability drivers (MoltenVK) are only listed when asked for; nothing else is needed.
  const auto instance_extensions = vk_call("vkEnumerateInstanceExtensionProperties", [&] {
    return context.enumerateInstanceExtensionProperties();
  });
  std::vector<const char*> enabled_instance_extensions;
  vk::InstanceCreateFlags instance_flags;
  if (has_extension(instance_extensions, VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME)) {
    enabled_instance_extensions.push_back(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME);
    instance_flags |= vk::InstanceCreateFlagBits::eEnumeratePortabilityKHR;
  }
  const vk::ApplicationInfo app_info("phongc", VK_MAKE_API_VERSION(0, 0, 1, 0), "phongc",
                                     VK_MAKE_API_VERSION(0, 0, 1, 0), api_version);
  vk::InstanceCreateInfo instance_info(instance_flags, &app_info, {}, enabled_instance_extensions);
  // With validation: the layer, the messenger (chained, so instance creation
  // is checked too) and the validation features.
  vk::DebugUtilsMessengerCreateInfoEXT messenger_info;
  vk::ValidationFeaturesEXT validation_features;
  if (validation_setup) {
    validation = std::make_unique<run_detail::ValidationLog>();
    enabled_instance_extensions.insert(enabled_instance_extensions.end(), validation_setup->extensions.begin(),
                                       validation_setup->extensions.end());
    instance_info.setPEnabledExtensionNames(enabled_instance_extensions);
    instance_info.setPEnabledLayerNames(validation_setup->layers);
    messenger_info = run_detail::messenger_info(*validation);
    validation_features.setEnabledValidationFeatures(validation_setup->enables);
    validation_features.pNext = &messenger_info;
    instance_info.pNext = &validation_features;
  }
  try {
    instance = vk::raii::Instance(context, instance_info);
    if (validation) messenger = vk::raii::DebugUtilsMessengerEXT(instance, messenger_info);
  } catch (const vk::SystemError& e) {
    // The loader's answer when it finds no driver at all.
    if (result_of(e) == vk::Result::eErrorIncompatibleDriver) throw VulkanFailure(kNoDevice, result_of(e));
    throw VulkanFailure(fmt::format("vkCreateInstance failed: {}", vk::to_string(result_of(e))), result_of(e));
  }

  vk::raii::PhysicalDevices devices = vk_call("vkEnumeratePhysicalDevices", [&] {
    return vk::raii::PhysicalDevices(instance);
  });
  if (devices.empty()) throw std::runtime_error(kNoDevice);

  // Device: the first whose name contains the filter (any, without one).
  std::vector<std::string> names;
  for (auto& candidate : devices) {
    const std::string name = candidate.getProperties().deviceName;
    names.push_back(name);
    if (!*physical_device && name.find(filter) != std::string::npos) {  // "" matches all.
      physical_device = std::move(candidate);
    }
  }
  if (!*physical_device) {
    std::string available;
    for (const auto& name : names) available += fmt::format("{}\"{}\"", available.empty() ? "" : ", ", name);
    throw std::runtime_error(
        fmt::format("no Vulkan device name contains \"{}\"; available devices: {}", filter, available));
  }
  const vk::PhysicalDeviceProperties properties = physical_device.getProperties();
  device_name = properties.deviceName.data();
  limits = properties.limits;
  memory_properties = physical_device.getMemoryProperties();

  const auto families = physical_device.getQueueFamilyProperties();
  const auto family = std::find_if(families.begin(), families.end(), [](const vk::QueueFamilyProperties& f) {
    return f.queueCount > 0 && (f.queueFlags & vk::QueueFlagBits::eCompute);
  });
  if (family == families.end()) {
    throw std::runtime_error(fmt::format("Vulkan device \"{}\" has no compute queue", device_name));
  }
  queue_family = static_cast<std::uint32_t>(family - families.begin());
  const std::uint32_t timestamp_bits = family->timestampValidBits;

  // Logical device: one compute queue, with every feature a probe's SPIR-V
  // capabilities may need (run_detail::Feature) that the device offers.
  using run_detail::Feature;
  run_detail::ShaderSupport& support = shader_support;
  support.device_name = device_name;
  support.vulkan_version = std::min(api_version, properties.apiVersion);
  // Records one feature's `offered` or `enabled` flag.
  using Flag = bool run_detail::FeatureState::*;
  constexpr Flag kOffered = &run_detail::FeatureState::offered;
  constexpr Flag kEnabled = &run_detail::FeatureState::enabled;
  const auto note = [&support](Flag flag, Feature feature, vk::Bool32 value) { support[feature].*flag = value == VK_TRUE; };

  const auto device_extensions = vk_call("vkEnumerateDeviceExtensionProperties", [&] {
    return physical_device.enumerateDeviceExtensionProperties();
  });
  std::vector<const char*> enabled_device_extensions;
  // Required wherever it is offered (portability implementations).
  constexpr const char* kPortabilitySubset = "VK_KHR_portability_subset";
  if (has_extension(device_extensions, kPortabilitySubset)) enabled_device_extensions.push_back(kPortabilitySubset);

  const vk::PhysicalDeviceFeatures available = physical_device.getFeatures();
  const auto note_core = [&](Flag flag, const vk::PhysicalDeviceFeatures& f) {
    note(flag, Feature::ShaderFloat64, f.shaderFloat64);
    note(flag, Feature::ShaderInt64, f.shaderInt64);
    note(flag, Feature::ShaderInt16, f.shaderInt16);
  };
  note_core(kOffered, available);

  // The rest live in feature structures: Vulkan11/12Features from 1.2 on
  // (which the per-feature structures must then not duplicate); before that,
  // 16-bit storage is core in 1.1 and float16/int8 and 8-bit storage come
  // from extensions. maintenance4 (core in 1.3, supported by every 1.3
  // device): SPIR-V 1.6 from glslang always states the workgroup size with
  // LocalSizeId, which needs it.
  vk::PhysicalDeviceVulkan11Features vulkan11;
  vk::PhysicalDeviceVulkan12Features vulkan12;
  vk::PhysicalDeviceVulkan13Features vulkan13;
  vk::PhysicalDevice16BitStorageFeatures storage16;
  vk::PhysicalDeviceShaderFloat16Int8Features float16_int8;
  vk::PhysicalDevice8BitStorageFeatures storage8;
  void* chain = nullptr;  // The device create info's pNext, built front first.
  const auto link = [&chain](auto& structure) {
    structure.pNext = chain;
    chain = &structure;
  };
  // Each takes the feature structure of any Vulkan version that has the members.
  const auto note_16bit_storage = [&](Flag flag, const auto& f) {
    note(flag, Feature::StorageBuffer16BitAccess, f.storageBuffer16BitAccess);
    note(flag, Feature::UniformAndStorageBuffer16BitAccess, f.uniformAndStorageBuffer16BitAccess);
    note(flag, Feature::StoragePushConstant16, f.storagePushConstant16);
    note(flag, Feature::StorageInputOutput16, f.storageInputOutput16);
  };
  const auto note_float16_int8 = [&](Flag flag, const auto& f) {
    note(flag, Feature::ShaderFloat16, f.shaderFloat16);
    note(flag, Feature::ShaderInt8, f.shaderInt8);
  };
  const auto note_8bit_storage = [&](Flag flag, const auto& f) {
    note(flag, Feature::StorageBuffer8BitAccess, f.storageBuffer8BitAccess);
    note(flag, Feature::UniformAndStorageBuffer8BitAccess, f.uniformAndStorageBuffer8BitAccess);
    note(flag, Feature::StoragePushConstant8, f.storagePushConstant8);
  };
  // The structures passed to vkCreateDevice start all-false; only the members
  // copied here from the queried ones are turned on.
  if (support.vulkan_version >= VK_API_VERSION_1_2) {
    const auto supported = physical_device.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan11Features,
                                                        vk::PhysicalDeviceVulkan12Features>();
    const auto& v11 = supported.get<vk::PhysicalDeviceVulkan11Features>();
    const auto& v12 = supported.get<vk::PhysicalDeviceVulkan12Features>();
    note_16bit_storage(kOffered, v11);
    note_float16_int8(kOffered, v12);
    note_8bit_storage(kOffered, v12);
    vulkan11.storageBuffer16BitAccess = v11.storageBuffer16BitAccess;
    vulkan11.uniformAndStorageBuffer16BitAccess = v11.uniformAndStorageBuffer16BitAccess;
    vulkan11.storagePushConstant16 = v11.storagePushConstant16;
    vulkan11.storageInputOutput16 = v11.storageInputOutput16;
    vulkan12.shaderFloat16 = v12.shaderFloat16;
    vulkan12.shaderInt8 = v12.shaderInt8;
    vulkan12.storageBuffer8BitAccess = v12.storageBuffer8BitAccess;
    vulkan12.uniformAndStorageBuffer8BitAccess = v12.uniformAndStorageBuffer8BitAccess;
    vulkan12.storagePushConstant8 = v12.storagePushConstant8;
    link(vulkan11);
    link(vulkan12);
    if (support.vulkan_version >= VK_API_VERSION_1_3) {
      const auto v13 = physical_device.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan13Features>();
      support.maintenance4 = v13.get<vk::PhysicalDeviceVulkan13Features>().maintenance4 == VK_TRUE;
      vulkan13.maintenance4 = support.maintenance4;
      link(vulkan13);
    }
  } else if (support.vulkan_version >= VK_API_VERSION_1_1) {
    const auto supported = physical_device.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDevice16BitStorageFeatures>();
    const auto& f16 = supported.get<vk::PhysicalDevice16BitStorageFeatures>();
    note_16bit_storage(kOffered, f16);
    storage16.storageBuffer16BitAccess = f16.storageBuffer16BitAccess;
    storage16.uniformAndStorageBuffer16BitAccess = f16.uniformAndStorageBuffer16BitAccess;
    storage16.storagePushConstant16 = f16.storagePushConstant16;
    storage16.storageInputOutput16 = f16.storageInputOutput16;
    link(storage16);
    if (has_extension(device_extensions, VK_KHR_SHADER_FLOAT16_INT8_EXTENSION_NAME)) {
      const auto ext = physical_device.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceShaderFloat16Int8Features>();
      const auto& f = ext.get<vk::PhysicalDeviceShaderFloat16Int8Features>();
      note_float16_int8(kOffered, f);
      float16_int8.shaderFloat16 = f.shaderFloat16;
      float16_int8.shaderInt8 = f.shaderInt8;
      enabled_device_extensions.push_back(VK_KHR_SHADER_FLOAT16_INT8_EXTENSION_NAME);
      link(float16_int8);
    }
    if (has_extension(device_extensions, VK_KHR_8BIT_STORAGE_EXTENSION_NAME)) {
      const auto ext = physical_device.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDevice8BitStorageFeatures>();
      const auto& f = ext.get<vk::PhysicalDevice8BitStorageFeatures>();
      note_8bit_storage(kOffered, f);
      storage8.storageBuffer8BitAccess = f.storageBuffer8BitAccess;
      storage8.uniformAndStorageBuffer8BitAccess = f.uniformAndStorageBuffer8BitAccess;
      storage8.storagePushConstant8 = f.storagePushConstant8;
      enabled_device_extensions.push_back(VK_KHR_8BIT_STORAGE_EXTENSION_NAME);
      link(storage8);
    }
  }
  vk::PhysicalDeviceFeatures features;
  features.shaderFloat64 = available.shaderFloat64;
  features.shaderInt64 = available.shaderInt64;
  features.shaderInt16 = available.shaderInt16;

  // What goes to vkCreateDevice is what the shader check calls enabled (the
  // structures that are not in the chain are all-false).
  note_core(kEnabled, features);
  if (support.vulkan_version >= VK_API_VERSION_1_2) {
    note_16bit_storage(kEnabled, vulkan11);
    note_float16_int8(kEnabled, vulkan12);
    note_8bit_storage(kEnabled, vulkan12);
  } else {
    note_16bit_storage(kEnabled, storage16);
    note_float16_int8(kEnabled, float16_int8);
    note_8bit_storage(kEnabled, storage8);
  }

  const float priority = 1.0f;
  const vk::DeviceQueueCreateInfo queue_info({}, queue_family, 1, &priority);
  vk::DeviceCreateInfo device_info({}, queue_info, {}, enabled_device_extensions, &features);
  device_info.pNext = chain;
  device = vk_call("vkCreateDevice", [&] { return vk::raii::Device(physical_device, device_info); });
  queue = vk::raii::Queue(device, queue_family, 0);

  command_pool = vk_call("vkCreateCommandPool", [&] {
    return vk::raii::CommandPool(
        device, vk::CommandPoolCreateInfo(vk::CommandPoolCreateFlagBits::eResetCommandBuffer, queue_family));
  });
  command_buffer = vk_call("vkAllocateCommandBuffers", [&] {
    vk::raii::CommandBuffers buffers(device,
                                     vk::CommandBufferAllocateInfo(*command_pool, vk::CommandBufferLevel::ePrimary, 1));
    return std::move(buffers.front());
  });
  fence = vk_call("vkCreateFence", [&] { return vk::raii::Fence(device, vk::FenceCreateInfo()); });
  if (timestamp_bits > 0) {
    timestamps = vk_call("vkCreateQueryPool", [&] {
      return vk::raii::QueryPool(device, vk::QueryPoolCreateInfo({}, vk::QueryType::eTimestamp, 2));
    });
    timestamp_mask = timestamp_bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << timestamp_bits) - 1;
    timestamp_period_ns = properties.limits.timestampPeriod;
  }

  // The layouts are the ABI, so they do not depend on the shader.
  const std::array<vk::DescriptorSetLayoutBinding, 3> bindings{{
      {probe_abi::kSamplesBinding, vk::DescriptorType::eStorageBuffer, 1, vk::ShaderStageFlagBits::eCompute},
      {probe_abi::kColorsBinding, vk::DescriptorType::eStorageBuffer, 1, vk::ShaderStageFlagBits::eCompute},
      {probe_abi::kValuesBinding, vk::DescriptorType::eUniformBuffer, 1, vk::ShaderStageFlagBits::eCompute},
  }};
  set_layout = vk_call("vkCreateDescriptorSetLayout", [&] {
    return vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, bindings));
  });
  const vk::PushConstantRange push_range(vk::ShaderStageFlagBits::eCompute, 0, sizeof(PushConstants));
  pipeline_layout = vk_call("vkCreatePipelineLayout", [&] {
    return vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, *set_layout, push_range));
  });
  const std::array<vk::DescriptorPoolSize, 2> pool_sizes{{
      {vk::DescriptorType::eStorageBuffer, 2},
      {vk::DescriptorType::eUniformBuffer, 1},
  }};
  descriptor_pool = vk_call("vkCreateDescriptorPool", [&] {
    // FreeDescriptorSet: the RAII set frees itself.
    return vk::raii::DescriptorPool(
        device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, pool_sizes));
  });
  descriptor_set = vk_call("vkAllocateDescriptorSets", [&] {
    vk::raii::DescriptorSets sets(device, vk::DescriptorSetAllocateInfo(*descriptor_pool, *set_layout));
    return std::move(sets.front());
  });
  upload_values({});  // Binding 2 is valid from the start.
}

// Called only when no dispatch is pending (the previous run waited on its
// fence), so the old buffers and the descriptor set may be replaced.
void ProbeRunner::Impl::ensure_capacity(std::uint32_t count, ColorFormat format) {
  // Colours stay as wide as the widest format so far, so alternating formats
  // do not reallocate back and forth.
  const vk::DeviceSize element = std::max<vk::DeviceSize>(color_element, probe_abi::color_element_bytes(format));
  const bool grow_samples = count > capacity;
  if (!grow_samples && element == color_element) return;
  std::uint32_t new_capacity = capacity;
  if (grow_samples) {
    // Grow geometrically so a rising series of runs does not reallocate each
    // time, but never past what one dispatch can address.
    const std::uint64_t limit = std::min<std::uint64_t>(
        {std::uint64_t{kWorkgroupSize} * limits.maxComputeWorkGroupCount[0],
         limits.maxStorageBufferRange / sizeof(SampleRecord), std::numeric_limits<std::uint32_t>::max()});
    const auto grown = static_cast<std::uint32_t>(
        std::max<std::uint64_t>(count, std::min<std::uint64_t>(std::uint64_t{capacity} * 2, limit)));
    new_capacity = std::max<std::uint32_t>(grown, 1024);
  }

  // Build both before replacing either, so a failed allocation leaves the old pair intact.
  constexpr auto kStorage = vk::BufferUsageFlagBits::eStorageBuffer;
  HostBuffer new_samples;
  if (grow_samples) {
    new_samples =
        create_host_buffer(device, memory_properties, vk::DeviceSize{new_capacity} * sizeof(SampleRecord), kStorage);
  }
  HostBuffer new_colors = create_host_buffer(device, memory_properties, vk::DeviceSize{new_capacity} * element,
                                             kStorage, vk::MemoryPropertyFlagBits::eHostCached);  // Read back by the host.

  const vk::DescriptorBufferInfo samples_info(grow_samples ? *new_samples.buffer : *samples_buffer.buffer, 0,
                                              VK_WHOLE_SIZE);
  const vk::DescriptorBufferInfo colors_info(*new_colors.buffer, 0, VK_WHOLE_SIZE);
  const std::array<vk::WriteDescriptorSet, 2> writes{{
      {*descriptor_set, probe_abi::kSamplesBinding, 0, vk::DescriptorType::eStorageBuffer, nullptr, samples_info},
      {*descriptor_set, probe_abi::kColorsBinding, 0, vk::DescriptorType::eStorageBuffer, nullptr, colors_info},
  }};
  device.updateDescriptorSets(writes, nullptr);

  if (grow_samples) samples_buffer = std::move(new_samples);
  colors_buffer = std::move(new_colors);
  capacity = new_capacity;
  color_element = element;
}

// Called only when no dispatch is pending. Binds `values` at kValuesBinding
// with a range of its size rounded up to 16 (std140 blocks are); empty values
// bind the whole zero-filled buffer. Everything past the values is zeroed, so
// a block larger than its values reads zeros, never an earlier scene's values.
void ProbeRunner::Impl::upload_values(const std::vector<std::byte>& values) {
  const vk::DeviceSize max_range = limits.maxUniformBufferRange;  // Checked against values.size() by the caller.
  const vk::DeviceSize range = std::min<vk::DeviceSize>((values.size() + 15) / 16 * 16, max_range);
  if (range > values_capacity || !*values_buffer.buffer) {
    const vk::DeviceSize grown = std::max({range, kMinValuesBytes, std::min(values_capacity * 2, max_range)});
    values_buffer = create_host_buffer(device, memory_properties, grown, vk::BufferUsageFlagBits::eUniformBuffer);
    values_capacity = grown;
  }
  auto* bytes = static_cast<std::byte*>(values_buffer.mapped);
  if (!values.empty()) std::memcpy(bytes, values.data(), values.size());
  std::fill(bytes + values.size(), bytes + values_capacity, std::byte{0});

  const vk::DescriptorBufferInfo values_info(*values_buffer.buffer, 0, values.empty() ? values_capacity : range);
  const vk::WriteDescriptorSet write(*descriptor_set, probe_abi::kValuesBinding, 0, vk::DescriptorType::eUniformBuffer,
                                     nullptr, values_info);
  device.updateDescriptorSets(write, nullptr);
}

Result<run_detail::ProbeShader> ProbeRunner::Impl::check(const std::vector<std::uint32_t>& spirv,
                                                         const std::vector<Sample>& samples,
                                                         const std::vector<std::byte>& values,
                                                         ColorFormat format) const {
  if (broken) return make<diag::RunnerBroken>(*broken);

  auto shader = run_detail::check_probe_spirv(spirv, shader_support, format);
  if (!shader) return shader.errors();

  if (values.size() > limits.maxUniformBufferRange) {
    return make<diag::DeviceLimit>(fmt::format(
        "{} bytes of run-time values do not fit the uniform buffer at binding {} on \"{}\": maxUniformBufferRange is "
        "{} bytes",
        values.size(), probe_abi::kValuesBinding, device_name, limits.maxUniformBufferRange));
  }
  const std::uint64_t max_groups = limits.maxComputeWorkGroupCount[0];
  const std::uint64_t max_samples = std::min<std::uint64_t>({max_groups * kWorkgroupSize,
                                                             limits.maxStorageBufferRange / sizeof(SampleRecord),
                                                             std::numeric_limits<std::uint32_t>::max()});
  if (samples.size() > max_samples) {
    return make<diag::DeviceLimit>(fmt::format(
        "{} samples do not fit one probe dispatch on \"{}\": it takes at most {} (maxComputeWorkGroupCount[0] = {} "
        "workgroups of {}; maxStorageBufferRange = {} bytes of {}-byte SampleRecords); split the sample set",
        samples.size(), device_name, max_samples, max_groups, kWorkgroupSize, limits.maxStorageBufferRange,
        sizeof(SampleRecord)));
  }
  return shader;
}

PreparedProbe ProbeRunner::Impl::prepare(const std::vector<std::uint32_t>& spirv, const run_detail::ProbeShader& shader,
                                         const std::vector<Sample>& samples, const std::vector<std::byte>& values,
                                         ColorFormat format, bool preset_colors) {
  const auto count = static_cast<std::uint32_t>(samples.size());  // Range checked by check().
  ensure_capacity(count, format);
  upload_values(values);

  // Upload: one SampleRecord per sample, w = 0.
  auto* records = static_cast<unsigned char*>(samples_buffer.mapped);
  for (std::uint32_t i = 0; i < count; ++i) {
    const Sample& s = samples[i];
    const SampleRecord record{{s.position[0], s.position[1], s.position[2], 0.0f},
                              {s.normal[0], s.normal[1], s.normal[2], 0.0f},
                              {s.color[0], s.color[1], s.color[2], 0.0f}};
    std::memcpy(records + std::size_t{i} * sizeof(SampleRecord), &record, sizeof record);
  }
  if (preset_colors && format == ColorFormat::Float64) {
    auto* colors = static_cast<std::uint64_t*>(colors_buffer.mapped);
    std::fill(colors, colors + std::size_t{count} * 4, kUnwrittenBits64);
  } else if (preset_colors) {
    auto* colors = static_cast<std::uint32_t*>(colors_buffer.mapped);
    std::fill(colors, colors + std::size_t{count} * 4, kUnwrittenBits);
  }

  // The pipeline is per shader; everything it binds to is cached.
  PreparedProbe probe;
  probe.count = count;
  probe.module = vk_call("vkCreateShaderModule", [&] {
    return vk::raii::ShaderModule(device, vk::ShaderModuleCreateInfo({}, spirv));
  });
  probe.pipeline = vk_call("vkCreateComputePipelines", [&] {
    const vk::PipelineShaderStageCreateInfo stage({}, vk::ShaderStageFlagBits::eCompute, *probe.module,
                                                  shader.entry_point.c_str());
    return vk::raii::Pipeline(device, nullptr, vk::ComputePipelineCreateInfo({}, stage, *pipeline_layout));
  });
  return probe;
}

std::optional<double> ProbeRunner::Impl::dispatch(PreparedProbe& probe, bool timed) {
  const bool gpu_timed = timed && *timestamps;
  vk_call("vkResetCommandBuffer", [&] { command_buffer.reset(); });
  vk_call("vkBeginCommandBuffer", [&] {
    command_buffer.begin(vk::CommandBufferBeginInfo(vk::CommandBufferUsageFlagBits::eOneTimeSubmit));
  });
  if (gpu_timed) {
    command_buffer.resetQueryPool(*timestamps, 0, 2);
    command_buffer.writeTimestamp(vk::PipelineStageFlagBits::eTopOfPipe, *timestamps, 0);
  }
  command_buffer.bindPipeline(vk::PipelineBindPoint::eCompute, *probe.pipeline);
  command_buffer.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *pipeline_layout, 0, *descriptor_set, nullptr);
  const PushConstants push{probe.count};
  command_buffer.pushConstants<PushConstants>(*pipeline_layout, vk::ShaderStageFlagBits::eCompute, 0, push);
  command_buffer.dispatch((probe.count + kWorkgroupSize - 1) / kWorkgroupSize, 1, 1);
  if (gpu_timed) command_buffer.writeTimestamp(vk::PipelineStageFlagBits::eBottomOfPipe, *timestamps, 1);
  // Shader writes must be visible to the host read that may follow. (Host
  // writes before the submission are made visible to the device by it.)
  const vk::MemoryBarrier to_host(vk::AccessFlagBits::eShaderWrite, vk::AccessFlagBits::eHostRead);
  command_buffer.pipelineBarrier(vk::PipelineStageFlagBits::eComputeShader, vk::PipelineStageFlagBits::eHost, {},
                                 to_host, nullptr, nullptr);
  vk_call("vkEndCommandBuffer", [&] { command_buffer.end(); });

  vk_call("vkResetFences", [&] { device.resetFences(*fence); });
  const vk::CommandBuffer submitted = *command_buffer;
  const auto host_start = std::chrono::steady_clock::now();
  vk_call("vkQueueSubmit", [&] { queue.submit(vk::SubmitInfo({}, {}, submitted), *fence); });
  const vk::Result waited = vk_call("vkWaitForFences", [&] {
    return device.waitForFences(*fence, VK_TRUE, kFenceTimeoutNs);
  });
  const auto host_end = std::chrono::steady_clock::now();
  if (waited != vk::Result::eSuccess) {
    // Still running: keep what it uses alive and stop using this device.
    in_flight_pipelines.push_back(std::move(probe.pipeline));
    in_flight_modules.push_back(std::move(probe.module));
    broken = fmt::format("a probe dispatch did not finish within {} s on \"{}\" ({})", kFenceTimeoutNs / 1000000000,
                         device_name, vk::to_string(waited));
    throw std::runtime_error(*broken);
  }

  if (!timed) return std::nullopt;
  if (!gpu_timed) return std::chrono::duration<double>(host_end - host_start).count();
  const auto [result, ticks] = vk_call("vkGetQueryPoolResults", [&] {
    return timestamps.getResults<std::uint64_t>(0, 2, 2 * sizeof(std::uint64_t), sizeof(std::uint64_t),
                                                vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
  });
  if (result != vk::Result::eSuccess) {
    throw std::runtime_error(fmt::format("vkGetQueryPoolResults returned {} after the dispatch finished",
                                         vk::to_string(result)));
  }
  // Modular difference: the counter may wrap within its valid bits.
  const std::uint64_t elapsed = ((ticks[1] & timestamp_mask) - (ticks[0] & timestamp_mask)) & timestamp_mask;
  return static_cast<double>(elapsed) * timestamp_period_ns * 1e-9;
}

namespace {

// Reads `count` colours of `Word` components (uint32_t for Float32, uint64_t
// for Float64; `Value` the matching float type) and widens them to double,
// exactly. Returns how many were still all `unwritten`, and the first.
template <class Word, class Value>
std::pair<std::uint32_t, std::uint32_t> widen_colors(const void* mapped, Word unwritten,
                                                     std::vector<std::array<double, 3>>& result) {
  static_assert(sizeof(Word) == sizeof(Value));
  const auto* words = static_cast<const Word*>(mapped);
  std::uint32_t skipped = 0;
  std::uint32_t first = 0;
  for (std::size_t i = 0; i < result.size(); ++i) {
    std::array<Word, 4> bits{};
    std::memcpy(bits.data(), words + i * 4, sizeof bits);
    if (std::all_of(bits.begin(), bits.end(), [unwritten](Word w) { return w == unwritten; })) {
      if (skipped++ == 0) first = static_cast<std::uint32_t>(i);
    }
    for (int c = 0; c < 3; ++c) {
      Value value;
      std::memcpy(&value, &bits[c], sizeof value);
      result[i][c] = static_cast<double>(value);
    }
  }
  return {skipped, first};
}

}  // namespace

std::vector<std::array<double, 3>> ProbeRunner::Impl::read_colors(std::uint32_t count, ColorFormat format) const {
  std::vector<std::array<double, 3>> result(count);
  const auto [unwritten, first_unwritten] =
      format == ColorFormat::Float64 ? widen_colors<std::uint64_t, double>(colors_buffer.mapped, kUnwrittenBits64, result)
                                     : widen_colors<std::uint32_t, float>(colors_buffer.mapped, kUnwrittenBits, result);
  if (unwritten != 0) {
    throw std::runtime_error(fmt::format(
        "the probe wrote no colour for {} of {} samples (first: sample {}); it must write colors[i] for every i < count",
        unwritten, count, first_unwritten));
  }
  return result;
}

ProbeRunner::ProbeRunner(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ProbeRunner::~ProbeRunner() = default;

const std::string& ProbeRunner::device_name() const { return impl_->device_name; }

Result<std::unique_ptr<ProbeRunner>> ProbeRunner::open(const std::string& device_filter,
                                                      std::optional<bool> validation) {
  std::unique_ptr<Impl> impl;
  try {
    impl = std::make_unique<Impl>();
  } catch (const std::exception& e) {
    return make<diag::NoVulkanLoader>(fmt::format(" ({})", e.what()));
  } catch (...) {
    return make<diag::NoVulkanLoader>("");
  }
  std::optional<run_detail::ValidationSetup> setup;
  if (run_detail::validation_wanted(validation)) {
    auto found = run_detail::validation_setup(impl->context);
    if (!found) return found.errors();
    setup = std::move(*found);
  }
  try {
    impl->open(device_filter, setup);
  } catch (const std::exception& e) {
    return make<diag::NoDevice>(e.what());
  } catch (...) {
    return make<diag::NoDevice>("opening the Vulkan device failed with an unknown exception");
  }
  run_detail::keep_driver_libraries_loaded();
  if (impl->validation)
    if (auto errors = run_detail::validation_errors(*impl->validation); !errors.empty()) return errors;
  return std::unique_ptr<ProbeRunner>(new ProbeRunner(std::move(impl)));
}

bool ProbeRunner::validating() const { return impl_->validation != nullptr; }

std::vector<std::string> ProbeRunner::take_validation_warnings() {
  return impl_->validation ? impl_->validation->take_warnings() : std::vector<std::string>{};
}

namespace {

// Runs `f` on a usable runner, turning every failure into a diagnostic; a lost
// device makes the runner unusable from then on.
template <class T, class Impl, class F>
Result<T> guarded(Impl& impl, const char* what, F&& f) {
  try {
    Result<T> result = std::forward<F>(f)();
    // Whatever the driver did, a call the layer reports as invalid fails.
    if (impl.validation)
      if (auto errors = run_detail::validation_errors(*impl.validation); !errors.empty()) return errors;
    return result;
  } catch (const VulkanFailure& e) {
    if (e.result == vk::Result::eErrorDeviceLost) impl.broken = e.what();
    return make<diag::VulkanCallFailed>(e.what());
  } catch (const std::exception& e) {
    return make<diag::VulkanCallFailed>(e.what());
  } catch (...) {
    return make<diag::VulkanCallFailed>(fmt::format("{} failed with an unknown exception", what));
  }
}

}  // namespace

Result<std::vector<std::array<double, 3>>> ProbeRunner::run(const std::vector<std::uint32_t>& spirv,
                                                            const std::vector<Sample>& samples,
                                                            const std::vector<std::byte>& values, ColorFormat format) {
  using Colors = std::vector<std::array<double, 3>>;
  Impl& impl = *impl_;
  return guarded<Colors>(impl, "running the probe", [&]() -> Result<Colors> {
    auto shader = impl.check(spirv, samples, values, format);
    if (!shader) return shader.errors();
    if (samples.empty()) return Colors{};
    PreparedProbe probe = impl.prepare(spirv, *shader, samples, values, format, /*preset_colors=*/true);
    impl.dispatch(probe, /*timed=*/false);
    return impl.read_colors(probe.count, format);
  });
}

Result<ProbeRunner::DispatchTiming> ProbeRunner::time_dispatches(const std::vector<std::uint32_t>& spirv,
                                                                 const std::vector<Sample>& samples,
                                                                 const std::vector<std::byte>& values, int warmup,
                                                                 int repetitions, ColorFormat format) {
  Impl& impl = *impl_;
  return guarded<DispatchTiming>(impl, "timing the probe", [&]() -> Result<DispatchTiming> {
    if (repetitions <= 0) {
      return make<diag::Misuse>(fmt::format("time_dispatches needs at least one timed repetition, got {}", repetitions));
    }
    if (warmup < 0) return make<diag::Misuse>(fmt::format("time_dispatches needs warmup >= 0, got {}", warmup));
    if (samples.empty()) return make<diag::Misuse>("time_dispatches needs at least one sample to dispatch");
    auto shader = impl.check(spirv, samples, values, format);
    if (!shader) return shader.errors();

    PreparedProbe probe = impl.prepare(spirv, *shader, samples, values, format, /*preset_colors=*/false);
    for (int i = 0; i < warmup; ++i) impl.dispatch(probe, /*timed=*/false);
    DispatchTiming timing;
    timing.clock = *impl.timestamps ? "gpu timestamps" : "host wall clock";
    timing.seconds.reserve(static_cast<std::size_t>(repetitions));
    for (int i = 0; i < repetitions; ++i) timing.seconds.push_back(*impl.dispatch(probe, /*timed=*/true));
    return timing;
  });
}

}  // namespace phongc
