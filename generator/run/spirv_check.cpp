#include "run/spirv_check.h"

#include <fmt/format.h>
#include <spirv-tools/libspirv.hpp>
#include <vulkan/vulkan_core.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <string_view>
#include <utility>

#include "common/probe_abi.h"

namespace phongc::run_detail {
namespace {

// The few SPIR-V enumerants the walk needs (SPIR-V 1.6 spec, section 3),
// spelled out so the run stage does not depend on a compiler's headers.
constexpr std::uint32_t kMagic = 0x07230203;
constexpr std::uint32_t kHeaderWords = 5;
constexpr std::uint32_t kOpCapability = 17;
constexpr std::uint32_t kOpEntryPoint = 15;
constexpr std::uint32_t kOpExecutionMode = 16;
constexpr std::uint32_t kOpExecutionModeId = 331;
constexpr std::uint32_t kOpDecorate = 71;
constexpr std::uint32_t kOpConstant = 43;
constexpr std::uint32_t kOpConstantComposite = 44;
constexpr std::uint32_t kOpSpecConstant = 50;
constexpr std::uint32_t kOpSpecConstantComposite = 51;
constexpr std::uint32_t kOpTypeFloat = 22;
constexpr std::uint32_t kOpTypeVector = 23;
constexpr std::uint32_t kOpTypeRuntimeArray = 29;
constexpr std::uint32_t kOpTypeStruct = 30;
constexpr std::uint32_t kOpTypePointer = 32;
constexpr std::uint32_t kOpVariable = 59;
constexpr std::uint32_t kExecutionModelGLCompute = 5;
constexpr std::uint32_t kExecutionModeLocalSize = 17;
constexpr std::uint32_t kExecutionModeLocalSizeId = 38;
constexpr std::uint32_t kDecorationBuiltIn = 11;
constexpr std::uint32_t kBuiltInWorkgroupSize = 25;
constexpr std::uint32_t kDecorationBufferBlock = 3;
constexpr std::uint32_t kDecorationBinding = 33;
constexpr std::uint32_t kDecorationDescriptorSet = 34;
constexpr std::uint32_t kStorageClassUniformConstant = 0;
constexpr std::uint32_t kStorageClassUniform = 2;
constexpr std::uint32_t kStorageClassStorageBuffer = 12;

// Capabilities that need a device feature (SPIR-V spec 3.31 for the numbers,
// the Vulkan spec's SPIR-V environment appendix for the features).
constexpr std::array<CapabilityFeature, kFeatureCount> kCapabilityFeatures{{
    {9, "Float16", Feature::ShaderFloat16},
    {10, "Float64", Feature::ShaderFloat64},
    {11, "Int64", Feature::ShaderInt64},
    {22, "Int16", Feature::ShaderInt16},
    {39, "Int8", Feature::ShaderInt8},
    {4433, "StorageBuffer16BitAccess", Feature::StorageBuffer16BitAccess},
    {4434, "UniformAndStorageBuffer16BitAccess", Feature::UniformAndStorageBuffer16BitAccess},
    {4435, "StoragePushConstant16", Feature::StoragePushConstant16},
    {4436, "StorageInputOutput16", Feature::StorageInputOutput16},
    {4448, "StorageBuffer8BitAccess", Feature::StorageBuffer8BitAccess},
    {4449, "UniformAndStorageBuffer8BitAccess", Feature::UniformAndStorageBuffer8BitAccess},
    {4450, "StoragePushConstant8", Feature::StoragePushConstant8},
}};
// Each feature once, so every one is reachable from a capability.
static_assert([] {
  std::array<int, kFeatureCount> seen{};
  for (const auto& c : kCapabilityFeatures) ++seen[static_cast<std::size_t>(c.feature)];
  for (const int n : seen) {
    if (n != 1) return false;
  }
  return true;
}());

Diagnostic invalid(const std::string& message) { return make<diag::ProbeSpirvInvalid>(message); }

// A literal string starting at words[first], bounded by `end` (exclusive).
std::optional<std::string> literal_string(const std::vector<std::uint32_t>& words, std::size_t first,
                                          std::size_t end) {
  std::string text;
  for (std::size_t i = first; i < end; ++i) {
    for (int byte = 0; byte < 4; ++byte) {
      const char c = static_cast<char>((words[i] >> (8 * byte)) & 0xffu);
      if (c == '\0') return text;
      text.push_back(c);
    }
  }
  return std::nullopt;  // Not terminated inside the instruction.
}

// Highest SPIR-V version (major << 16 | minor << 8) each Vulkan version accepts
// without extensions, and the validator environment for it.
std::pair<std::uint32_t, spv_target_env> spirv_for_vulkan(std::uint32_t vulkan_version) {
  const std::uint32_t minor = VK_API_VERSION_MINOR(vulkan_version);
  if (VK_API_VERSION_MAJOR(vulkan_version) > 1 || minor >= 3) return {0x00010600, SPV_ENV_VULKAN_1_3};
  if (minor == 2) return {0x00010500, SPV_ENV_VULKAN_1_2};
  if (minor == 1) return {0x00010300, SPV_ENV_VULKAN_1_1};
  return {0x00010000, SPV_ENV_VULKAN_1_0};
}

std::string version_text(std::uint32_t spirv_version) {
  return fmt::format("{}.{}", (spirv_version >> 16) & 0xffu, (spirv_version >> 8) & 0xffu);
}

struct EntryPoint {
  std::uint32_t id = 0;
  std::string name;
};

// A module-scope variable in a storage class that descriptors back.
struct ResourceVariable {
  std::uint32_t id = 0;
  std::uint32_t storage_class = 0;
  std::uint32_t pointer_type = 0;
};

// What the runner's descriptor set layout has at each binding of set 0.
const char* abi_descriptor(std::uint32_t binding) {
  if (binding == probe_abi::kSamplesBinding || binding == probe_abi::kColorsBinding) return "a storage buffer";
  if (binding == probe_abi::kValuesBinding) return "a uniform buffer";
  return nullptr;
}

// How probe_abi names a colours element type, for messages.
const char* format_text(probe_abi::ColorFormat format) {
  return format == probe_abi::ColorFormat::Float64 ? "ColorFormat::Float64 (dvec4 colors[], 32 bytes per sample)"
                                                   : "ColorFormat::Float32 (vec4 colors[], 16 bytes per sample)";
}

}  // namespace

const char* feature_name(Feature feature) {
  switch (feature) {
    case Feature::ShaderFloat64: return "shaderFloat64";
    case Feature::ShaderInt64: return "shaderInt64";
    case Feature::ShaderInt16: return "shaderInt16";
    case Feature::ShaderFloat16: return "shaderFloat16";
    case Feature::ShaderInt8: return "shaderInt8";
    case Feature::StorageBuffer16BitAccess: return "storageBuffer16BitAccess";
    case Feature::UniformAndStorageBuffer16BitAccess: return "uniformAndStorageBuffer16BitAccess";
    case Feature::StoragePushConstant16: return "storagePushConstant16";
    case Feature::StorageInputOutput16: return "storageInputOutput16";
    case Feature::StorageBuffer8BitAccess: return "storageBuffer8BitAccess";
    case Feature::UniformAndStorageBuffer8BitAccess: return "uniformAndStorageBuffer8BitAccess";
    case Feature::StoragePushConstant8: return "storagePushConstant8";
  }
  return "(unknown feature)";
}

const std::array<CapabilityFeature, kFeatureCount>& capability_features() { return kCapabilityFeatures; }

std::optional<std::vector<std::uint32_t>> declared_capabilities(const std::vector<std::uint32_t>& spirv) {
  if (spirv.size() < kHeaderWords || spirv[0] != kMagic) return std::nullopt;
  std::vector<std::uint32_t> capabilities;
  for (std::size_t at = kHeaderWords; at < spirv.size();) {
    const std::uint32_t count = spirv[at] >> 16;
    if (count == 0 || count > spirv.size() - at) return std::nullopt;
    if ((spirv[at] & 0xffffu) == kOpCapability && count >= 2) capabilities.push_back(spirv[at + 1]);
    at += count;
  }
  return capabilities;
}

Result<ProbeShader> check_probe_spirv(const std::vector<std::uint32_t>& spirv, const ShaderSupport& support,
                                      probe_abi::ColorFormat format) {
  if (spirv.empty()) return invalid("the module is empty");
  if (spirv[0] != kMagic) {
    return invalid(fmt::format("word 0 is {:#010x}, not the SPIR-V magic number {:#010x}{}", spirv[0], kMagic,
                               spirv[0] == 0x03022307 ? " (the module is byte-swapped)" : ""));
  }
  if (spirv.size() <= kHeaderWords) {
    return invalid(fmt::format("{} words is too short: the header alone is {} words and a module needs instructions",
                               spirv.size(), kHeaderWords));
  }

  // Walk the instruction stream once, collecting what the ABI checks need.
  std::vector<EntryPoint> entry_points;
  std::vector<std::pair<std::uint32_t, std::array<std::uint32_t, 3>>> local_sizes;     // entry id -> size
  std::vector<std::pair<std::uint32_t, std::array<std::uint32_t, 3>>> local_size_ids;  // entry id -> ids
  std::optional<std::uint32_t> workgroup_size_id;  // Decorated BuiltIn WorkgroupSize: overrides the modes.
  std::map<std::uint32_t, std::uint32_t> scalar_constants;                 // id -> 32-bit value
  std::map<std::uint32_t, std::vector<std::uint32_t>> composite_constants;  // id -> constituent ids
  std::vector<std::uint32_t> capabilities;
  std::map<std::uint32_t, std::uint32_t> descriptor_sets, bindings;  // variable id -> decoration value
  std::map<std::uint32_t, std::vector<std::uint32_t>> decorations;   // id -> decorations without operands
  std::map<std::uint32_t, std::uint32_t> pointee;                    // pointer type id -> pointee type id
  std::map<std::uint32_t, std::vector<std::uint32_t>> structs;            // struct type id -> member type ids
  std::map<std::uint32_t, std::uint32_t> runtime_arrays;                   // type id -> element type id
  std::map<std::uint32_t, std::pair<std::uint32_t, std::uint32_t>> vectors;  // type id -> (component, count)
  std::map<std::uint32_t, std::uint32_t> float_widths;                     // type id -> width in bits
  std::vector<ResourceVariable> resources;
  for (std::size_t at = kHeaderWords; at < spirv.size();) {
    const std::uint32_t opcode = spirv[at] & 0xffffu;
    const std::uint32_t count = spirv[at] >> 16;
    if (count == 0 || count > spirv.size() - at) {
      return invalid(fmt::format("the instruction at word {} (opcode {}) has word count {}, but {} words remain", at,
                                 opcode, count, spirv.size() - at));
    }
    const std::size_t end = at + count;
    if (opcode == kOpCapability && count >= 2) {
      capabilities.push_back(spirv[at + 1]);
    } else if (opcode == kOpEntryPoint && count >= 4) {
      if (spirv[at + 1] == kExecutionModelGLCompute) {
        auto name = literal_string(spirv, at + 3, end);
        if (!name) return invalid(fmt::format("the OpEntryPoint at word {} has an unterminated name", at));
        entry_points.push_back({spirv[at + 2], std::move(*name)});
      }
    } else if ((opcode == kOpExecutionMode || opcode == kOpExecutionModeId) && count == 6) {
      const std::array<std::uint32_t, 3> operands{spirv[at + 3], spirv[at + 4], spirv[at + 5]};
      if (opcode == kOpExecutionMode && spirv[at + 2] == kExecutionModeLocalSize) {
        local_sizes.push_back({spirv[at + 1], operands});
      } else if (opcode == kOpExecutionModeId && spirv[at + 2] == kExecutionModeLocalSizeId) {
        local_size_ids.push_back({spirv[at + 1], operands});
      }
    } else if (opcode == kOpDecorate && count >= 4 && spirv[at + 2] == kDecorationBuiltIn &&
               spirv[at + 3] == kBuiltInWorkgroupSize) {
      workgroup_size_id = spirv[at + 1];
    } else if (opcode == kOpDecorate && count >= 3) {
      const std::uint32_t target = spirv[at + 1], decoration = spirv[at + 2];
      if (decoration == kDecorationDescriptorSet && count >= 4) descriptor_sets[target] = spirv[at + 3];
      if (decoration == kDecorationBinding && count >= 4) bindings[target] = spirv[at + 3];
      if (count == 3) decorations[target].push_back(decoration);
    } else if (opcode == kOpTypeStruct && count >= 2) {
      structs[spirv[at + 1]].assign(spirv.begin() + static_cast<std::ptrdiff_t>(at + 2),
                                    spirv.begin() + static_cast<std::ptrdiff_t>(end));
    } else if (opcode == kOpTypeRuntimeArray && count == 3) {
      runtime_arrays[spirv[at + 1]] = spirv[at + 2];
    } else if (opcode == kOpTypeVector && count == 4) {
      vectors[spirv[at + 1]] = {spirv[at + 2], spirv[at + 3]};
    } else if (opcode == kOpTypeFloat && count >= 3) {
      float_widths[spirv[at + 1]] = spirv[at + 2];
    } else if (opcode == kOpTypePointer && count == 4) {
      pointee[spirv[at + 1]] = spirv[at + 3];
    } else if (opcode == kOpVariable && count >= 4) {
      const std::uint32_t storage_class = spirv[at + 3];
      if (storage_class == kStorageClassUniformConstant || storage_class == kStorageClassUniform ||
          storage_class == kStorageClassStorageBuffer) {
        resources.push_back({spirv[at + 2], storage_class, spirv[at + 1]});
      }
    } else if ((opcode == kOpConstant || opcode == kOpSpecConstant) && count == 4) {
      scalar_constants[spirv[at + 2]] = spirv[at + 3];  // Spec constants: the runner specialises nothing.
    } else if ((opcode == kOpConstantComposite || opcode == kOpSpecConstantComposite) && count >= 3) {
      composite_constants[spirv[at + 2]].assign(spirv.begin() + static_cast<std::ptrdiff_t>(at + 3),
                                                spirv.begin() + static_cast<std::ptrdiff_t>(end));
    }
    at = end;
  }
  // The value of a 32-bit integer constant, if `id` is one.
  const auto constant = [&scalar_constants](std::uint32_t id) -> std::optional<std::uint32_t> {
    const auto it = scalar_constants.find(id);
    if (it == scalar_constants.end()) return std::nullopt;
    return it->second;
  };

  // Version: the device must accept it (this is also the validator's environment).
  const std::uint32_t version = spirv[1];
  const auto [max_version, env] = spirv_for_vulkan(support.vulkan_version);
  if ((version & 0xff0000ffu) != 0 || version < 0x00010000) {
    return invalid(fmt::format("word 1 ({:#010x}) is not a SPIR-V version", version));
  }
  if (version > max_version) {
    return invalid(fmt::format("SPIR-V {} needs a newer Vulkan than the device's {}.{}, which takes SPIR-V {} at most",
                               version_text(version), VK_API_VERSION_MAJOR(support.vulkan_version),
                               VK_API_VERSION_MINOR(support.vulkan_version), version_text(max_version)));
  }

  // Full validation, so nothing malformed reaches the driver's compiler.
  std::vector<std::string> messages;
  spvtools::SpirvTools tools(env);
  tools.SetMessageConsumer([&messages](spv_message_level_t level, const char*, const spv_position_t& position,
                                       const char* message) {
    if (level <= SPV_MSG_ERROR && messages.size() < 5) {
      messages.push_back(fmt::format("word {}: {}", position.index, message ? message : "(no message)"));
    }
  });
  if (!tools.Validate(spirv)) {
    std::string text = "SPIRV-Tools validation failed";
    for (const auto& m : messages) text += "\n  " + m;
    return invalid(text);
  }

  // The ABI: one GLCompute entry point ("main" when there are several) whose
  // workgroup is kWorkgroupSize x 1 x 1.
  if (entry_points.empty()) return invalid("no GLCompute entry point (is this a compute shader?)");
  const EntryPoint* entry = &entry_points.front();
  for (const auto& e : entry_points) {
    if (e.name == "main") entry = &e;
  }
  for (const auto& [id, ids] : local_size_ids) {
    if (id == entry->id && !support.maintenance4) {
      return invalid("the LocalSizeId execution mode needs the maintenance4 feature, which the device lacks");
    }
  }

  // The workgroup size in effect: the WorkgroupSize built-in wins over the
  // execution modes; LocalSizeId names constants. Sizes that cannot be
  // resolved here are left to the driver.
  std::optional<std::array<std::uint32_t, 3>> size;
  for (const auto& [id, literal] : local_sizes) {
    if (id == entry->id) size = literal;
  }
  for (const auto& [id, ids] : local_size_ids) {
    if (id != entry->id) continue;
    const auto x = constant(ids[0]), y = constant(ids[1]), z = constant(ids[2]);
    if (x && y && z) size = std::array<std::uint32_t, 3>{*x, *y, *z};
  }
  if (workgroup_size_id) {
    const auto it = composite_constants.find(*workgroup_size_id);
    if (it != composite_constants.end() && it->second.size() == 3) {
      const auto x = constant(it->second[0]), y = constant(it->second[1]), z = constant(it->second[2]);
      if (x && y && z) size = std::array<std::uint32_t, 3>{*x, *y, *z};
    }
  }
  constexpr std::array<std::uint32_t, 3> kExpected{probe_abi::kWorkgroupSize, 1, 1};
  if (size && *size != kExpected) {
    return invalid(fmt::format("entry point \"{}\" has local size {}x{}x{}; probe_abi requires {}x1x1", entry->name,
                               (*size)[0], (*size)[1], (*size)[2], probe_abi::kWorkgroupSize));
  }

  // Capabilities that need a device feature: the device must offer it and the
  // runner must have enabled it, or creating the module is invalid usage.
  for (const std::uint32_t capability : capabilities) {
    const auto known = std::find_if(kCapabilityFeatures.begin(), kCapabilityFeatures.end(),
                                    [capability](const CapabilityFeature& c) { return c.capability == capability; });
    if (known == kCapabilityFeatures.end()) continue;
    const FeatureState state = support[known->feature];
    if (!state.offered) {
      return make<diag::MissingFeature>(feature_name(known->feature), known->name, support.device_name,
                                        "does not offer");
    }
    if (!state.enabled) {
      return make<diag::MissingFeature>(feature_name(known->feature), known->name, support.device_name,
                                        "offers but the runner did not enable");
    }
  }

  // Descriptors: each must be one the runner's layout has (probe_abi: set 0,
  // storage buffers at 0 and 1, the values' uniform buffer at 2), one
  // descriptor each; a pipeline that uses others is invalid, and drivers need
  // not survive it.
  const auto has_decoration = [&decorations](std::uint32_t id, std::uint32_t decoration) {
    const auto it = decorations.find(id);
    return it != decorations.end() &&
           std::find(it->second.begin(), it->second.end(), decoration) != it->second.end();
  };
  for (const ResourceVariable& variable : resources) {
    const auto set = descriptor_sets.find(variable.id);
    const auto binding = bindings.find(variable.id);
    // Descriptors have both (the validator sees to that); anything else is not one.
    if (set == descriptor_sets.end() || binding == bindings.end()) continue;
    const auto where = fmt::format("the descriptor at set {}, binding {}", set->second, binding->second);
    const char* expected = abi_descriptor(binding->second);
    if (set->second != 0 || expected == nullptr) {
      return invalid(fmt::format("{} is not in probe_abi, which has set 0 with storage buffers at bindings {} and {} "
                                 "and a uniform buffer at binding {}",
                                 where, probe_abi::kSamplesBinding, probe_abi::kColorsBinding,
                                 probe_abi::kValuesBinding));
    }
    // The block is the pointee itself; an array of blocks is several descriptors.
    const auto type = pointee.find(variable.pointer_type);
    const bool block = type != pointee.end() && structs.count(type->second) != 0;
    const char* actual = "an image, sampler or other non-buffer descriptor";
    if (variable.storage_class == kStorageClassStorageBuffer) {
      actual = "a storage buffer";
    } else if (variable.storage_class == kStorageClassUniform) {
      actual = type != pointee.end() && has_decoration(type->second, kDecorationBufferBlock) ? "a storage buffer"
                                                                                             : "a uniform buffer";
    }
    if (variable.storage_class != kStorageClassUniformConstant && !block) {
      return invalid(fmt::format("{} is an array of descriptors; probe_abi has one {} there", where, expected));
    }
    if (std::string_view(actual) != expected) {
      return invalid(fmt::format("{} is {}; probe_abi has {} there", where, actual, expected));
    }

    // The colours: a block ending in a runtime array of 4-component float
    // vectors, whose width must be the format's (other shapes are left alone).
    if (binding->second != probe_abi::kColorsBinding) continue;
    const auto block_type = structs.find(type->second);  // Exists: `block` holds here.
    if (block_type == structs.end() || block_type->second.empty()) continue;
    const auto& members = block_type->second;
    const auto array = runtime_arrays.find(members.back());
    if (array == runtime_arrays.end()) continue;
    const auto vector = vectors.find(array->second);
    if (vector == vectors.end() || vector->second.second != 4) continue;
    const auto width = float_widths.find(vector->second.first);
    if (width == float_widths.end() || (width->second != 32 && width->second != 64)) continue;
    const auto written = width->second == 64 ? probe_abi::ColorFormat::Float64 : probe_abi::ColorFormat::Float32;
    if (written != format) {
      return make<diag::Misuse>(fmt::format("the probe writes its colours (binding {}) as {}, but was run for {}",
                                            probe_abi::kColorsBinding, format_text(written), format_text(format)));
    }
  }

  return ProbeShader{entry->name, std::move(capabilities)};
}

}  // namespace phongc::run_detail
