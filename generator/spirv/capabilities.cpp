#include "spirv/capabilities.h"

#include <algorithm>
#include <array>

namespace phongc::spirv {
namespace {

constexpr const char* kVulkan10 = "1.0";

// Indexed by Feature.
constexpr std::array<FeatureInfo, kFeatureCount> kFeatures{{
    {"shaderFloat64", "VkPhysicalDeviceFeatures", nullptr, kVulkan10, nullptr},
    {"shaderInt64", "VkPhysicalDeviceFeatures", nullptr, kVulkan10, nullptr},
    {"shaderInt16", "VkPhysicalDeviceFeatures", nullptr, kVulkan10, nullptr},
    {"shaderFloat16", "VkPhysicalDeviceShaderFloat16Int8Features", "VK_KHR_shader_float16_int8", "1.2",
     "VkPhysicalDeviceVulkan12Features"},
    {"shaderInt8", "VkPhysicalDeviceShaderFloat16Int8Features", "VK_KHR_shader_float16_int8", "1.2",
     "VkPhysicalDeviceVulkan12Features"},
    {"storageBuffer16BitAccess", "VkPhysicalDevice16BitStorageFeatures", "VK_KHR_16bit_storage", "1.1",
     "VkPhysicalDeviceVulkan11Features"},
    {"uniformAndStorageBuffer16BitAccess", "VkPhysicalDevice16BitStorageFeatures", "VK_KHR_16bit_storage", "1.1",
     "VkPhysicalDeviceVulkan11Features"},
    {"storagePushConstant16", "VkPhysicalDevice16BitStorageFeatures", "VK_KHR_16bit_storage", "1.1",
     "VkPhysicalDeviceVulkan11Features"},
    {"storageInputOutput16", "VkPhysicalDevice16BitStorageFeatures", "VK_KHR_16bit_storage", "1.1",
     "VkPhysicalDeviceVulkan11Features"},
    {"storageBuffer8BitAccess", "VkPhysicalDevice8BitStorageFeatures", "VK_KHR_8bit_storage", "1.2",
     "VkPhysicalDeviceVulkan12Features"},
    {"uniformAndStorageBuffer8BitAccess", "VkPhysicalDevice8BitStorageFeatures", "VK_KHR_8bit_storage", "1.2",
     "VkPhysicalDeviceVulkan12Features"},
    {"storagePushConstant8", "VkPhysicalDevice8BitStorageFeatures", "VK_KHR_8bit_storage", "1.2",
     "VkPhysicalDeviceVulkan12Features"},
}};

using C = spv::Capability;
constexpr std::array<CapabilityInfo, 14> kCapabilities{{
    {C::Shader, "Shader", std::nullopt},
    {C::Matrix, "Matrix", std::nullopt},
    {C::Float16, "Float16", Feature::ShaderFloat16},
    {C::Float64, "Float64", Feature::ShaderFloat64},
    {C::Int64, "Int64", Feature::ShaderInt64},
    {C::Int16, "Int16", Feature::ShaderInt16},
    {C::Int8, "Int8", Feature::ShaderInt8},
    {C::StorageBuffer16BitAccess, "StorageBuffer16BitAccess", Feature::StorageBuffer16BitAccess},
    {C::UniformAndStorageBuffer16BitAccess, "UniformAndStorageBuffer16BitAccess",
     Feature::UniformAndStorageBuffer16BitAccess},
    {C::StoragePushConstant16, "StoragePushConstant16", Feature::StoragePushConstant16},
    {C::StorageInputOutput16, "StorageInputOutput16", Feature::StorageInputOutput16},
    {C::StorageBuffer8BitAccess, "StorageBuffer8BitAccess", Feature::StorageBuffer8BitAccess},
    {C::UniformAndStorageBuffer8BitAccess, "UniformAndStorageBuffer8BitAccess",
     Feature::UniformAndStorageBuffer8BitAccess},
    {C::StoragePushConstant8, "StoragePushConstant8", Feature::StoragePushConstant8},
}};

// Each feature reached from exactly one capability: none the device check
// could never ask for, none asked for twice.
static_assert([] {
  std::array<int, kFeatureCount> seen{};
  for (const auto& c : kCapabilities)
    if (c.feature) ++seen[static_cast<std::size_t>(*c.feature)];
  return std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; });
}());

}  // namespace

const FeatureInfo& feature_info(Feature feature) { return kFeatures.at(static_cast<std::size_t>(feature)); }

const CapabilityInfo* capability_info(spv::Capability capability) {
  const auto it = std::find_if(kCapabilities.begin(), kCapabilities.end(),
                               [capability](const CapabilityInfo& c) { return c.capability == capability; });
  return it == kCapabilities.end() ? nullptr : &*it;
}

}  // namespace phongc::spirv
