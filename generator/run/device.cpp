#include "run/device.h"

#include <fmt/format.h>
#include <strings.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <future>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string_view>
#include <thread>
#include <vector>

#include "run/keep_loaded.h"
#include "run/run.h"
#include "run/vulkan_call.h"

namespace phongc {
namespace {
// Mesa's switch for its disk cache; MESA_GLSL_CACHE_DISABLE is its older name.
constexpr const char* kMesaShaderCacheDisable = "MESA_SHADER_CACHE_DISABLE";
}  // namespace
}  // namespace phongc

namespace phongc::run_detail {
namespace {

constexpr const char* kNoDevice = "no Vulkan device found; install mesa-vulkan-drivers for lavapipe";

std::string version_text(std::uint32_t version) {
  return fmt::format("{}.{}", VK_API_VERSION_MAJOR(version), VK_API_VERSION_MINOR(version));
}

bool has_extension(const std::vector<vk::ExtensionProperties>& extensions, const char* name) {
  return std::any_of(extensions.begin(), extensions.end(),
                     [name](const vk::ExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

// The instance's API version: what the loader supports, at least 1.1 and at
// most 1.3 (what these headers and the runners know).
std::uint32_t instance_version(const vk::raii::Context& context) {
  if (context.getDispatcher()->vkEnumerateInstanceVersion == nullptr) {
    throw std::runtime_error("the Vulkan loader only supports Vulkan 1.0; phongc needs a 1.1 loader");
  }
  const std::uint32_t loader_version =
      vk_call("vkEnumerateInstanceVersion", [&] { return context.enumerateInstanceVersion(); });
  if (loader_version < VK_API_VERSION_1_1) {
    throw std::runtime_error(
        fmt::format("the Vulkan loader supports Vulkan {}; phongc needs 1.1", version_text(loader_version)));
  }
  return std::min(VK_MAKE_API_VERSION(0, VK_API_VERSION_MAJOR(loader_version), VK_API_VERSION_MINOR(loader_version), 0),
                  VK_API_VERSION_1_3);
}

void create_instance(Device& d, const std::optional<ValidationSetup>& validation_setup) {
  d.api_version = instance_version(d.context);
  // Portability drivers (MoltenVK) are only listed when asked for; nothing else is needed.
  const auto instance_extensions = vk_call("vkEnumerateInstanceExtensionProperties",
                                           [&] { return d.context.enumerateInstanceExtensionProperties(); });
  std::vector<const char*> extensions;
  vk::InstanceCreateFlags flags;
  if (has_extension(instance_extensions, VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME)) {
    extensions.push_back(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME);
    flags |= vk::InstanceCreateFlagBits::eEnumeratePortabilityKHR;
  }
  const vk::ApplicationInfo app_info("phongc", VK_MAKE_API_VERSION(0, 0, 1, 0), "phongc",
                                     VK_MAKE_API_VERSION(0, 0, 1, 0), d.api_version);
  vk::InstanceCreateInfo instance_info(flags, &app_info, {}, extensions);
  // With validation: the layer, the messenger (chained, so instance creation
  // is checked too) and the validation features.
  vk::DebugUtilsMessengerCreateInfoEXT messenger;
  vk::ValidationFeaturesEXT features;
  if (validation_setup) {
    d.validation = std::make_unique<ValidationLog>();
    extensions.insert(extensions.end(), validation_setup->extensions.begin(), validation_setup->extensions.end());
    instance_info.setPEnabledExtensionNames(extensions);
    instance_info.setPEnabledLayerNames(validation_setup->layers);
    messenger = messenger_info(*d.validation);
    features.setEnabledValidationFeatures(validation_setup->enables);
    features.pNext = &messenger;
    instance_info.pNext = &features;
  }
  try {
    d.instance = vk::raii::Instance(d.context, instance_info);
    if (d.validation) d.messenger = vk::raii::DebugUtilsMessengerEXT(d.instance, messenger);
  } catch (const vk::SystemError& e) {
    // The loader's answer when it finds no driver at all.
    if (result_of(e) == vk::Result::eErrorIncompatibleDriver) throw VulkanFailure(kNoDevice, result_of(e));
    throw VulkanFailure(fmt::format("vkCreateInstance failed: {}", vk::to_string(result_of(e))), result_of(e));
  }
}

// Mesa's drivers, by their VkDriverId (every Mesa driver also says "Mesa"
// in driverInfo: "Mesa 22.3.6"; the ids cover a build that does not).
bool is_mesa(const vk::PhysicalDeviceDriverProperties& driver) {
  using Id = vk::DriverId;
  static constexpr std::array kMesa = {Id::eMesaRadv, Id::eIntelOpenSourceMESA, Id::eMesaLlvmpipe, Id::eMesaTurnip,
                                       Id::eMesaV3Dv, Id::eMesaPanvk,           Id::eMesaVenus,    Id::eMesaDozen,
                                       Id::eMesaNvk};
  return std::find(kMesa.begin(), kMesa.end(), driver.driverID) != kMesa.end() ||
         std::string_view(driver.driverInfo.data()).find("Mesa") != std::string_view::npos;
}

// Mesa's reading of a boolean variable (util's env_var_as_boolean): 1, true,
// y, yes; 0, false, n, no (any case); anything else is the default.
std::optional<bool> mesa_boolean(const char* value) {
  const auto is = [&](const char* word) { return ::strcasecmp(value, word) == 0; };
  if (is("1") || is("true") || is("y") || is("yes")) return true;
  if (is("0") || is("false") || is("n") || is("no")) return false;
  return std::nullopt;
}

// Where Mesa keeps its cache: MESA_SHADER_CACHE_DIR (MESA_GLSL_CACHE_DIR
// before it), else $XDG_CACHE_HOME/mesa_shader_cache, else
// $HOME/.cache/mesa_shader_cache.
std::string mesa_cache_directory() {
  for (const char* variable : {"MESA_SHADER_CACHE_DIR", "MESA_GLSL_CACHE_DIR"})
    if (const char* dir = std::getenv(variable); dir != nullptr && *dir != '\0')
      return fmt::format("{} ({})", dir, variable);
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0')
    return fmt::format("{}/mesa_shader_cache", xdg);
  const char* home = std::getenv("HOME");
  return fmt::format("{}/.cache/mesa_shader_cache", home != nullptr ? home : "~");
}

// Mesa's disk cache as this process's environment sets it (Mesa 22.3's
// disk_cache_enabled: off for a set-user-ID process, else as
// MESA_SHADER_CACHE_DISABLE says, or MESA_GLSL_CACHE_DISABLE where that is
// unset; on by default). Another driver's own cache cannot be seen from here.
DriverShaderCache mesa_shader_cache() {
  using Disk = DriverShaderCache::Disk;
  if (::geteuid() != ::getuid()) return {Disk::Off, "Mesa turns it off in a set-user-ID process"};
  for (const char* variable : {kMesaShaderCacheDisable, "MESA_GLSL_CACHE_DISABLE"}) {
    const char* value = std::getenv(variable);
    if (value == nullptr) continue;
    const std::optional<bool> disabled = mesa_boolean(value);
    if (disabled && *disabled) return {Disk::Off, fmt::format("{}={}", variable, value)};
    const char* unread = disabled ? "" : " (not a boolean Mesa reads: its default)";
    return {Disk::On, fmt::format("{}={}{}, in {}", variable, value, unread, mesa_cache_directory())};
  }
  return {Disk::On, fmt::format("Mesa's default (MESA_SHADER_CACHE_DISABLE unset), in {}", mesa_cache_directory())};
}

DriverShaderCache shader_cache_of(const vk::raii::PhysicalDevice& physical_device, std::uint32_t api_version) {
  if (api_version < VK_API_VERSION_1_2) {
    return {DriverShaderCache::Disk::Unknown,
            "the device is older than Vulkan 1.2, which names its driver; drivers keep shader caches of their own"};
  }
  const auto properties =
      physical_device.getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceDriverProperties>();
  const auto& driver = properties.get<vk::PhysicalDeviceDriverProperties>();
  if (is_mesa(driver)) return mesa_shader_cache();
  return {DriverShaderCache::Disk::Unknown,
          fmt::format("{} keeps shader caches of its own, which phongc cannot see", driver.driverName.data())};
}

// The first device whose name contains the filter (any, without one).
void select_physical_device(Device& d, const std::string& filter) {
  vk::raii::PhysicalDevices devices =
      vk_call("vkEnumeratePhysicalDevices", [&] { return vk::raii::PhysicalDevices(d.instance); });
  if (devices.empty()) throw std::runtime_error(kNoDevice);
  std::vector<std::string> names;
  for (auto& candidate : devices) {
    const std::string name = candidate.getProperties().deviceName;
    names.push_back(name);
    if (!*d.physical_device && name.find(filter) != std::string::npos) {  // "" matches all.
      d.physical_device = std::move(candidate);
    }
  }
  if (!*d.physical_device) {
    std::string available;
    for (const auto& name : names) available += fmt::format("{}\"{}\"", available.empty() ? "" : ", ", name);
    throw std::runtime_error(
        fmt::format("no Vulkan device name contains \"{}\"; available devices: {}", filter, available));
  }
  const vk::PhysicalDeviceProperties properties = d.physical_device.getProperties();
  d.name = properties.deviceName.data();
  d.limits = properties.limits;
  d.memory_properties = d.physical_device.getMemoryProperties();
  d.shader_support.device_name = d.name;
  d.shader_support.vulkan_version = std::min(d.api_version, properties.apiVersion);
  d.timestamp_period_ns = properties.limits.timestampPeriod;
  d.shader_cache = shader_cache_of(d.physical_device, d.shader_support.vulkan_version);
}

void select_queue_family(Device& d, QueueUse use) {
  const vk::QueueFlags needed = use == QueueUse::Compute ? vk::QueueFlags(vk::QueueFlagBits::eCompute)
                                                         : vk::QueueFlagBits::eGraphics | vk::QueueFlagBits::eCompute;
  const auto families = d.physical_device.getQueueFamilyProperties();
  const auto family = std::find_if(families.begin(), families.end(), [needed](const vk::QueueFamilyProperties& f) {
    return f.queueCount > 0 && (f.queueFlags & needed) == needed;
  });
  if (family == families.end()) {
    throw std::runtime_error(fmt::format("Vulkan device \"{}\" has no queue family with {}", d.name,
                                         use == QueueUse::Compute ? "compute" : "graphics and compute"));
  }
  d.queue_family = static_cast<std::uint32_t>(family - families.begin());
  d.timestamp_bits = family->timestampValidBits;
}

// The feature structures passed to vkCreateDevice. They start all-false;
// only the members copied from the queried ones are turned on. Not copyable:
// `chain` points into it.
struct FeatureRequest {
  vk::PhysicalDeviceFeatures core;
  vk::PhysicalDeviceVulkan11Features vulkan11;
  vk::PhysicalDeviceVulkan12Features vulkan12;
  vk::PhysicalDeviceVulkan13Features vulkan13;
  vk::PhysicalDevice16BitStorageFeatures storage16;
  vk::PhysicalDeviceShaderFloat16Int8Features float16_int8;
  vk::PhysicalDevice8BitStorageFeatures storage8;
  std::vector<const char*> extensions;
  void* chain = nullptr;  // The device create info's pNext, built front first.

  FeatureRequest() = default;
  FeatureRequest(const FeatureRequest&) = delete;
  FeatureRequest& operator=(const FeatureRequest&) = delete;
  template <class S>
  void link(S& structure) {
    structure.pNext = chain;
    chain = &structure;
  }
};

// The groups of feature flags a shader may need, each the same members in
// the feature structure of any Vulkan version that has them (the 1.1
// extension structures and Vulkan11/12Features alike). One list per group
// serves reading a structure's flags and copying them into the request.
// `visit(feature, member)` is called for each member, in the group's order.
constexpr auto kCoreFeatures = [](auto& f, auto&& visit) {
  visit(Feature::ShaderFloat64, f.shaderFloat64);
  visit(Feature::ShaderInt64, f.shaderInt64);
  visit(Feature::ShaderInt16, f.shaderInt16);
};
constexpr auto k16BitStorage = [](auto& f, auto&& visit) {
  visit(Feature::StorageBuffer16BitAccess, f.storageBuffer16BitAccess);
  visit(Feature::UniformAndStorageBuffer16BitAccess, f.uniformAndStorageBuffer16BitAccess);
  visit(Feature::StoragePushConstant16, f.storagePushConstant16);
  visit(Feature::StorageInputOutput16, f.storageInputOutput16);
};
constexpr auto kFloat16Int8 = [](auto& f, auto&& visit) {
  visit(Feature::ShaderFloat16, f.shaderFloat16);
  visit(Feature::ShaderInt8, f.shaderInt8);
};
constexpr auto k8BitStorage = [](auto& f, auto&& visit) {
  visit(Feature::StorageBuffer8BitAccess, f.storageBuffer8BitAccess);
  visit(Feature::UniformAndStorageBuffer8BitAccess, f.uniformAndStorageBuffer8BitAccess);
  visit(Feature::StoragePushConstant8, f.storagePushConstant8);
};

// Records each of the group's features as offered or enabled, from `f`.
using Flag = bool FeatureState::*;
constexpr Flag kOffered = &FeatureState::offered;
constexpr Flag kEnabled = &FeatureState::enabled;
template <class Group, class F>
void note(ShaderSupport& s, Flag flag, Group group, const F& f) {
  group(f, [&](Feature feature, vk::Bool32 value) { s[feature].*flag = value == VK_TRUE; });
}
// Sets each of the group's members in `to` to its value in `from`.
template <class Group, class To, class From>
void copy(Group group, To& to, const From& from) {
  std::vector<vk::Bool32> values;  // In the group's order.
  group(from, [&](Feature, vk::Bool32 value) { values.push_back(value); });
  std::size_t next = 0;
  group(to, [&](Feature, vk::Bool32& member) { member = values[next++]; });
}

// From 1.2 on the features live in Vulkan11/12Features (which the
// per-feature structures must then not duplicate). maintenance4 (core in 1.3,
// supported by every 1.3 device): SPIR-V 1.6 from glslang always states the
// workgroup size with LocalSizeId, which needs it. dynamicRendering (1.3) for
// the renderer.
void request_vulkan12(Device& d, QueueUse use, FeatureRequest& r) {
  ShaderSupport& support = d.shader_support;
  const auto supported = d.physical_device.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan11Features,
                                                        vk::PhysicalDeviceVulkan12Features>();
  const auto& v11 = supported.get<vk::PhysicalDeviceVulkan11Features>();
  const auto& v12 = supported.get<vk::PhysicalDeviceVulkan12Features>();
  note(support, kOffered, k16BitStorage, v11);
  note(support, kOffered, kFloat16Int8, v12);
  note(support, kOffered, k8BitStorage, v12);
  copy(k16BitStorage, r.vulkan11, v11);
  copy(kFloat16Int8, r.vulkan12, v12);
  copy(k8BitStorage, r.vulkan12, v12);
  r.link(r.vulkan11);
  r.link(r.vulkan12);
  if (support.vulkan_version < VK_API_VERSION_1_3) return;
  const auto v13 = d.physical_device.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan13Features>();
  const auto& f13 = v13.get<vk::PhysicalDeviceVulkan13Features>();
  support.maintenance4 = f13.maintenance4 == VK_TRUE;
  r.vulkan13.maintenance4 = support.maintenance4;
  d.dynamic_rendering = use == QueueUse::GraphicsAndCompute && f13.dynamicRendering == VK_TRUE;
  r.vulkan13.dynamicRendering = d.dynamic_rendering;
  r.link(r.vulkan13);
}

// Before 1.2: 16-bit storage is core in 1.1; float16/int8 and 8-bit storage
// come from extensions.
void request_vulkan11(Device& d, const std::vector<vk::ExtensionProperties>& extensions, FeatureRequest& r) {
  ShaderSupport& support = d.shader_support;
  const auto supported =
      d.physical_device.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDevice16BitStorageFeatures>();
  const auto& f16 = supported.get<vk::PhysicalDevice16BitStorageFeatures>();
  note(support, kOffered, k16BitStorage, f16);
  copy(k16BitStorage, r.storage16, f16);
  r.link(r.storage16);
  if (has_extension(extensions, VK_KHR_SHADER_FLOAT16_INT8_EXTENSION_NAME)) {
    const auto ext =
        d.physical_device.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceShaderFloat16Int8Features>();
    const auto& f = ext.get<vk::PhysicalDeviceShaderFloat16Int8Features>();
    note(support, kOffered, kFloat16Int8, f);
    copy(kFloat16Int8, r.float16_int8, f);
    r.extensions.push_back(VK_KHR_SHADER_FLOAT16_INT8_EXTENSION_NAME);
    r.link(r.float16_int8);
  }
  if (has_extension(extensions, VK_KHR_8BIT_STORAGE_EXTENSION_NAME)) {
    const auto ext =
        d.physical_device.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDevice8BitStorageFeatures>();
    const auto& f = ext.get<vk::PhysicalDevice8BitStorageFeatures>();
    note(support, kOffered, k8BitStorage, f);
    copy(k8BitStorage, r.storage8, f);
    r.extensions.push_back(VK_KHR_8BIT_STORAGE_EXTENSION_NAME);
    r.link(r.storage8);
  }
}

// Every feature a shader's SPIR-V capabilities may need (Feature) that the
// device offers; what goes to vkCreateDevice is what the shader check calls
// enabled (the structures that are not in the chain are all-false).
void request_features(Device& d, QueueUse use, FeatureRequest& r) {
  const auto extensions = vk_call("vkEnumerateDeviceExtensionProperties",
                                  [&] { return d.physical_device.enumerateDeviceExtensionProperties(); });
  // Required wherever it is offered (portability implementations).
  constexpr const char* kPortabilitySubset = "VK_KHR_portability_subset";
  if (has_extension(extensions, kPortabilitySubset)) r.extensions.push_back(kPortabilitySubset);

  ShaderSupport& support = d.shader_support;
  const vk::PhysicalDeviceFeatures available = d.physical_device.getFeatures();
  note(support, kOffered, kCoreFeatures, available);
  copy(kCoreFeatures, r.core, available);
  if (support.vulkan_version >= VK_API_VERSION_1_2) {
    request_vulkan12(d, use, r);
  } else if (support.vulkan_version >= VK_API_VERSION_1_1) {
    request_vulkan11(d, extensions, r);
  }
  note(support, kEnabled, kCoreFeatures, r.core);
  if (support.vulkan_version >= VK_API_VERSION_1_2) {
    note(support, kEnabled, k16BitStorage, r.vulkan11);
    note(support, kEnabled, kFloat16Int8, r.vulkan12);
    note(support, kEnabled, k8BitStorage, r.vulkan12);
  } else {
    note(support, kEnabled, k16BitStorage, r.storage16);
    note(support, kEnabled, kFloat16Int8, r.float16_int8);
    note(support, kEnabled, k8BitStorage, r.storage8);
  }
}

void create_device(Device& d, QueueUse use) {
  FeatureRequest request;
  request_features(d, use, request);
  const float priority = 1.0f;
  const vk::DeviceQueueCreateInfo queue_info({}, d.queue_family, 1, &priority);
  vk::DeviceCreateInfo device_info({}, queue_info, {}, request.extensions, &request.core);
  device_info.pNext = request.chain;
  d.device = vk_call("vkCreateDevice", [&] { return vk::raii::Device(d.physical_device, device_info); });
  d.queue = vk::raii::Queue(d.device, d.queue_family, 0);
  d.command_pool = vk_call("vkCreateCommandPool", [&] {
    return vk::raii::CommandPool(
        d.device, vk::CommandPoolCreateInfo(vk::CommandPoolCreateFlagBits::eResetCommandBuffer, d.queue_family));
  });
  d.command_buffer = vk_call("vkAllocateCommandBuffers", [&] {
    vk::raii::CommandBuffers buffers(
        d.device, vk::CommandBufferAllocateInfo(*d.command_pool, vk::CommandBufferLevel::ePrimary, 1));
    return std::move(buffers.front());
  });
  d.fence = vk_call("vkCreateFence", [&] { return vk::raii::Fence(d.device, vk::FenceCreateInfo()); });
}

// What abandon() keeps: allocated once and never freed, so no destructor at
// exit reaches it (a pointer in a static keeps it reachable for leak checkers).
struct Abandoned {
  std::mutex mutex;
  std::vector<std::shared_ptr<void>> owners;
  // Counted by address, so runners sharing a device count it once (a broken
  // device is never freed, so its address is never reused).
  std::set<const Device*> broken_devices;
};
Abandoned& abandoned() {
  static auto* const kept = new Abandoned;  // NOLINT: leaked on purpose.
  return *kept;
}

// The stages_key of every pipeline created in this process (whichever device).
// Allocated once and never freed, as Abandoned is.
bool first_creation_in_process(std::size_t key) {
  struct Created {
    std::mutex mutex;
    std::set<std::size_t> keys;
  };
  static auto* const created = new Created;  // NOLINT: leaked on purpose.
  const std::lock_guard lock(created->mutex);
  return created->keys.insert(key).second;
}

}  // namespace

void abandon(std::shared_ptr<void> owner) {
  Abandoned& a = abandoned();
  const std::lock_guard lock(a.mutex);
  a.owners.push_back(std::move(owner));
}

bool abandoned_any() {
  Abandoned& a = abandoned();
  const std::lock_guard lock(a.mutex);
  return !a.owners.empty();
}

std::size_t broken_devices_with(const Device& d) {
  Abandoned& a = abandoned();
  const std::lock_guard lock(a.mutex);
  a.broken_devices.insert(&d);
  return a.broken_devices.size();
}

Diagnostic too_many_abandoned(const Device& broken) {
  return make<diag::RunnerBroken>(
      fmt::format("{}; no new device takes its place: this process has abandoned {} devices, the most it abandons "
                  "(docs/checking.md \"Limits\")",
                  *broken.broken, kMaxAbandonedDevices));
}

std::string not_finished(const Device& d, std::chrono::nanoseconds timeout) {
  return fmt::format("did not finish within {:g} s on \"{}\"", std::chrono::duration<double>(timeout).count(), d.name);
}

std::size_t stages_key(const std::vector<PipelineStage>& stages) {
  std::string identity;
  for (const PipelineStage& stage : stages) {
    identity += *stage.entry_point;
    identity += '\0';
    identity.append(reinterpret_cast<const char*>(stage.spirv->data()), stage.spirv->size() * sizeof(std::uint32_t));
  }
  return std::hash<std::string>{}(identity);
}

SharedPipelineCache new_pipeline_cache(const Device& d) {
  return std::make_shared<vk::raii::PipelineCache>(vk_call(
      "vkCreatePipelineCache", [&] { return vk::raii::PipelineCache(d.device, vk::PipelineCacheCreateInfo()); }));
}

CreatedPipeline create_pipeline_within(const std::shared_ptr<Device>& d, std::chrono::nanoseconds timeout,
                                       const std::string& what, std::size_t key, CreatePipeline create,
                                       SharedPipelineCache cache) {
  if (!cache) cache = new_pipeline_cache(*d);
  // The thread holds the device, the cache and its own task: all outlive a late finish.
  struct Created {
    vk::Pipeline pipeline;
    double seconds;
  };
  auto task = std::make_shared<std::packaged_task<Created()>>([d, cache, create = std::move(create)] {
    TimedPipeline timed = create(d->device, *cache);
    return Created{timed.pipeline.release(), timed.seconds};
  });
  std::future<Created> created = task->get_future();
  std::thread worker([task] { (*task)(); });
  if (created.wait_for(timeout) == std::future_status::ready) {
    worker.join();
    const Created done = created.get();
    CreatedPipeline out{vk::raii::Pipeline(d->device, done.pipeline), {}};
    out.creation.seconds = done.seconds;
    out.creation.first_in_process = first_creation_in_process(key);
    return out;
  }
  worker.detach();
  abandon(cache);  // Still in use by the late creation.
  d->broken = fmt::format("{} {}", what, not_finished(*d, timeout));
  throw std::runtime_error(*d->broken);
}

void Device::wait_idle() noexcept {
  if (!*device) return;
  try {
    device.waitIdle();
  } catch (...) {  // NOLINT: a lost device is idle enough.
  }
}

void Device::begin_commands() {
  vk_call("vkResetCommandBuffer", [&] { command_buffer.reset(); });
  vk_call("vkBeginCommandBuffer",
          [&] { command_buffer.begin(vk::CommandBufferBeginInfo(vk::CommandBufferUsageFlagBits::eOneTimeSubmit)); });
}

Device::Waited Device::submit_and_wait(std::chrono::nanoseconds timeout) {
  vk_call("vkEndCommandBuffer", [&] { command_buffer.end(); });
  vk_call("vkResetFences", [&] { device.resetFences(*fence); });
  const vk::CommandBuffer submitted = *command_buffer;
  const auto start = std::chrono::steady_clock::now();
  vk_call("vkQueueSubmit", [&] { queue.submit(vk::SubmitInfo({}, {}, submitted), *fence); });
  const vk::Result waited = vk_call("vkWaitForFences", [&] {
    return device.waitForFences(*fence, VK_TRUE, static_cast<std::uint64_t>(timeout.count()));
  });
  return {waited, std::chrono::steady_clock::now() - start};
}

Result<std::unique_ptr<Device>> open_device(const std::string& filter, std::optional<bool> validation, QueueUse use) {
  std::unique_ptr<Device> d;
  try {
    d = std::make_unique<Device>();
  } catch (const std::exception& e) {
    return make<diag::NoVulkanLoader>(fmt::format(" ({})", e.what()));
  } catch (...) {
    return make<diag::NoVulkanLoader>("");
  }
  std::optional<ValidationSetup> setup;
  if (validation_wanted(validation)) {
    auto found = validation_setup(d->context);
    if (!found) return found.errors();
    setup = std::move(*found);
  }
  try {
    create_instance(*d, setup);
    select_physical_device(*d, filter);
    select_queue_family(*d, use);
    create_device(*d, use);
  } catch (const std::exception& e) {
    return make<diag::NoDevice>(e.what());
  } catch (...) {
    return make<diag::NoDevice>("opening the Vulkan device failed with an unknown exception");
  }
  keep_driver_libraries_loaded();
  d->filter = filter;
  d->validation_requested = validation;
  d->use = use;
  if (d->validation)
    if (auto errors = validation_errors(*d->validation); !errors.empty()) return errors;
  return d;
}

Result<std::unique_ptr<Device>> reopen_device(const Device& broken) {
  return open_device(broken.filter, broken.validation_requested, broken.use);
}

Diagnostic unrecoverable(const Device& broken, const std::vector<Diagnostic>& why) {
  std::vector<std::string> messages;
  for (const Diagnostic& d : why) messages.push_back(d.message);
  return make<diag::RunnerBroken>(
      fmt::format("{}; no new device could take its place: {}", *broken.broken, fmt::join(messages, "; ")));
}

std::chrono::nanoseconds clamp_timeout(std::chrono::nanoseconds timeout) {
  return std::clamp<std::chrono::nanoseconds>(timeout, kMinDeviceTimeout, kMaxDeviceTimeout);
}

}  // namespace phongc::run_detail

namespace phongc {

const char* name(DriverShaderCache::Disk disk) {
  switch (disk) {
    case DriverShaderCache::Disk::Off: return "off";
    case DriverShaderCache::Disk::On: return "on";
    case DriverShaderCache::Disk::Unknown: return "unknown";
  }
  return "unknown";
}

void turn_driver_shader_caches_off() { ::setenv(kMesaShaderCacheDisable, "true", 1); }

DriverShaderCachesOff::DriverShaderCachesOff() {
  if (const char* value = std::getenv(kMesaShaderCacheDisable)) saved_ = value;
  turn_driver_shader_caches_off();
}

DriverShaderCachesOff::~DriverShaderCachesOff() {
  saved_ ? ::setenv(kMesaShaderCacheDisable, saved_->c_str(), 1) : ::unsetenv(kMesaShaderCacheDisable);
}

}  // namespace phongc
