#pragma once
// What SPIR-V capabilities ask of a Vulkan device (Vulkan spec, "SPIR-V
// Environment": the capabilities table): one table, which the device check
// (run/spirv_check.h) refuses a module by and the reflection JSON
// (emit/reflection.h) tells a renderer from, so the two cannot disagree.
#include <spirv/unified1/spirv.hpp11>

#include <cstddef>
#include <optional>

namespace phongc::spirv {

// The device features capabilities phongc's modules may declare depend on.
enum class Feature {
  ShaderFloat64,                       // VkPhysicalDeviceFeatures
  ShaderInt64,                         // VkPhysicalDeviceFeatures
  ShaderInt16,                         // VkPhysicalDeviceFeatures
  ShaderFloat16,                       // VkPhysicalDeviceShaderFloat16Int8Features / Vulkan12Features
  ShaderInt8,                          // VkPhysicalDeviceShaderFloat16Int8Features / Vulkan12Features
  StorageBuffer16BitAccess,            // VkPhysicalDevice16BitStorageFeatures / Vulkan11Features
  UniformAndStorageBuffer16BitAccess,  // ditto
  StoragePushConstant16,               // ditto
  StorageInputOutput16,                // ditto
  StorageBuffer8BitAccess,             // VkPhysicalDevice8BitStorageFeatures / Vulkan12Features
  UniformAndStorageBuffer8BitAccess,   // ditto
  StoragePushConstant8,                // ditto
};
inline constexpr std::size_t kFeatureCount = 12;
static_assert(static_cast<std::size_t>(Feature::StoragePushConstant8) + 1 == kFeatureCount);

// Where a renderer finds a feature and turns it on.
struct FeatureInfo {
  const char* member;          // The VkBool32 member, e.g. "shaderFloat16".
  const char* feature_struct;  // The struct that has it, e.g. "VkPhysicalDeviceShaderFloat16Int8Features".
  const char* extension;       // The device extension that brought it, e.g. "VK_KHR_shader_float16_int8"; null in 1.0.
  const char* core_version;    // The Vulkan version it is core in without the extension: "1.0", "1.1", "1.2".
  const char* core_struct;     // Where that version also has it, e.g. "VkPhysicalDeviceVulkan12Features"; null in 1.0.
};
const FeatureInfo& feature_info(Feature feature);

// The Vulkan member name, e.g. "shaderFloat64".
inline const char* feature_name(Feature feature) { return feature_info(feature).member; }

struct CapabilityInfo {
  spv::Capability capability;
  const char* name;                // As the SPIR-V spec spells it: spirv-headers has no names, SPIRV-Tools none public.
  std::optional<Feature> feature;  // None where every Vulkan device has it (Shader, Matrix).
};

// What the table says of `capability`: every capability that needs a feature,
// and every one phongc's modules declare; null for any other.
const CapabilityInfo* capability_info(spv::Capability capability);

}  // namespace phongc::spirv
