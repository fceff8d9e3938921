#include "run/spirv_check.h"

#include <fmt/format.h>
#include <vulkan/vulkan_core.h>
#include <spirv-tools/libspirv.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "common/probe_abi.h"
#include "common/target_env.h"
#include "spirv/module.h"

namespace phongc::run_detail {
namespace {

// How a module is refused: ProbeSpirvInvalid, or GraphicsSpirvInvalid naming the stage.
using Invalid = spirv::Refusal;

struct EntryPoint {
  spv::ExecutionModel model{};
  std::uint32_t id = 0;
  std::string name;
};

// A module-scope variable in a storage class that descriptors back.
struct ResourceVariable {
  std::uint32_t id = 0;
  spv::StorageClass storage_class{};
  std::uint32_t pointer_type = 0;
};

// What one pass over the instructions collects for the checks.
struct ModuleFacts {
  std::uint32_t version = 0;  // The header's SPIR-V version, as spirv::Module has it.
  std::vector<EntryPoint> entry_points;
  std::vector<std::pair<std::uint32_t, std::array<std::uint32_t, 3>>> local_sizes;     // entry id -> size
  std::vector<std::pair<std::uint32_t, std::array<std::uint32_t, 3>>> local_size_ids;  // entry id -> ids
  std::optional<std::uint32_t> workgroup_size_id;           // Decorated BuiltIn WorkgroupSize: overrides the modes.
  std::map<std::uint32_t, std::uint32_t> scalar_constants;  // id -> 32-bit value
  std::map<std::uint32_t, std::vector<std::uint32_t>> composite_constants;  // id -> constituent ids
  std::vector<std::uint32_t> capabilities;
  std::map<std::uint32_t, std::uint32_t> descriptor_sets, bindings;          // variable id -> decoration value
  std::map<std::uint32_t, std::vector<spv::Decoration>> decorations;         // id -> decorations without operands
  std::map<std::uint32_t, std::uint32_t> pointee;                            // pointer type id -> pointee type id
  std::map<std::uint32_t, std::vector<std::uint32_t>> structs;               // struct type id -> member type ids
  std::map<std::uint32_t, std::uint32_t> runtime_arrays;                     // type id -> element type id
  std::map<std::uint32_t, std::pair<std::uint32_t, std::uint32_t>> vectors;  // type id -> (component, count)
  std::map<std::uint32_t, std::uint32_t> float_widths;                       // type id -> width in bits
  std::set<std::uint32_t> sampled_images;                                    // OpTypeSampledImage ids
  std::vector<ResourceVariable> resources;

  // The value of a 32-bit integer constant, if `id` is one.
  std::optional<std::uint32_t> constant(std::uint32_t id) const {
    const auto it = scalar_constants.find(id);
    if (it == scalar_constants.end()) return std::nullopt;
    return it->second;
  }
  bool has_decoration(std::uint32_t id, spv::Decoration decoration) const {
    const auto it = decorations.find(id);
    return it != decorations.end() && std::find(it->second.begin(), it->second.end(), decoration) != it->second.end();
  }
};

// Records what the checks need of the entry points, execution modes,
// decorations and constants. Operand indices count the result type and id
// (SPIR-V spec, section 3.32, each instruction's operand list).
void record_execution(ModuleFacts& f, const spirv::Instruction& in) {
  const std::size_t n = in.operands.size();
  switch (in.opcode) {
    case spv::Op::OpCapability: f.capabilities.push_back(in.word(0)); break;
    case spv::Op::OpEntryPoint:
      f.entry_points.push_back({static_cast<spv::ExecutionModel>(in.word(0)), in.word(1), in.string(2)});
      break;
    case spv::Op::OpExecutionMode:
    case spv::Op::OpExecutionModeId: {
      if (n != 5) break;  // Entry, mode and three sizes: LocalSize or LocalSizeId.
      const std::array<std::uint32_t, 3> sizes{in.word(2), in.word(3), in.word(4)};
      const auto mode = static_cast<spv::ExecutionMode>(in.word(1));
      if (in.opcode == spv::Op::OpExecutionMode && mode == spv::ExecutionMode::LocalSize)
        f.local_sizes.push_back({in.word(0), sizes});
      if (in.opcode == spv::Op::OpExecutionModeId && mode == spv::ExecutionMode::LocalSizeId)
        f.local_size_ids.push_back({in.word(0), sizes});
      break;
    }
    case spv::Op::OpDecorate: {
      const std::uint32_t target = in.word(0);
      const auto decoration = static_cast<spv::Decoration>(in.word(1));
      if (decoration == spv::Decoration::BuiltIn && n >= 3 &&
          static_cast<spv::BuiltIn>(in.word(2)) == spv::BuiltIn::WorkgroupSize) {
        f.workgroup_size_id = target;
      } else {
        if (decoration == spv::Decoration::DescriptorSet && n >= 3) f.descriptor_sets[target] = in.word(2);
        if (decoration == spv::Decoration::Binding && n >= 3) f.bindings[target] = in.word(2);
        if (n == 2) f.decorations[target].push_back(decoration);
      }
      break;
    }
    case spv::Op::OpConstant:
    case spv::Op::OpSpecConstant:
      // 32-bit ones only; spec constants keep their defaults: the runner specialises nothing.
      if (in.operands.at(2).word_count == 1) f.scalar_constants[in.word(1)] = in.word(2);
      break;
    case spv::Op::OpConstantComposite:
    case spv::Op::OpSpecConstantComposite: f.composite_constants[in.word(1)] = in.words_from(2); break;
    default: break;
  }
}

void record_type(ModuleFacts& f, const spirv::Instruction& in) {
  switch (in.opcode) {
    case spv::Op::OpTypeStruct: f.structs[in.word(0)] = in.words_from(1); break;
    case spv::Op::OpTypeRuntimeArray: f.runtime_arrays[in.word(0)] = in.word(1); break;
    case spv::Op::OpTypeVector: f.vectors[in.word(0)] = {in.word(1), in.word(2)}; break;
    case spv::Op::OpTypeFloat: f.float_widths[in.word(0)] = in.word(1); break;
    case spv::Op::OpTypeSampledImage: f.sampled_images.insert(in.word(0)); break;
    case spv::Op::OpTypePointer: f.pointee[in.word(0)] = in.word(2); break;
    case spv::Op::OpVariable: {
      const auto storage_class = static_cast<spv::StorageClass>(in.word(2));
      if (storage_class == spv::StorageClass::UniformConstant || storage_class == spv::StorageClass::Uniform ||
          storage_class == spv::StorageClass::StorageBuffer) {
        f.resources.push_back({in.word(1), storage_class, in.word(0)});
      }
      break;
    }
    default: break;
  }
}

// The module read (spirv/module.h: header, word counts, operands), then one
// pass over its instructions.
Result<ModuleFacts> walk(const std::vector<std::uint32_t>& spirv, const Invalid& invalid) {
  const auto module = spirv::read_module(spirv, invalid);
  if (!module) return module.errors();
  ModuleFacts facts;
  facts.version = module->version;
  for (const spirv::Instruction& instruction : module->instructions) {
    record_execution(facts, instruction);
    record_type(facts, instruction);
  }
  return facts;
}

// Version (well-formed: the reader refuses one that is not): the device must
// accept it (this is also the validator's environment); then full validation, so nothing malformed reaches the
// driver's compiler.
std::optional<Diagnostic> check_version_and_validate(const std::vector<std::uint32_t>& spirv, std::uint32_t version,
                                                     const ShaderSupport& support, const Invalid& invalid) {
  const TargetEnv env = newest_target_env(support.vulkan_version);
  const std::uint32_t max_version = spirv_version(env);
  if (version > max_version) {
    return invalid(fmt::format("SPIR-V {} needs a newer Vulkan than the device's {}.{}, which takes SPIR-V {} at most",
                               spirv::version_text(version), VK_API_VERSION_MAJOR(support.vulkan_version),
                               VK_API_VERSION_MINOR(support.vulkan_version), spirv::version_text(max_version)));
  }
  std::vector<std::string> messages;
  spvtools::SpirvTools tools(spirv::tools_env(env));
  tools.SetMessageConsumer(
      [&messages](spv_message_level_t level, const char*, const spv_position_t& position, const char* message) {
        if (level <= SPV_MSG_ERROR && messages.size() < 5) {
          messages.push_back(fmt::format("word {}: {}", position.index, message ? message : "(no message)"));
        }
      });
  if (!tools.Validate(spirv)) {
    std::string text = "SPIRV-Tools validation failed";
    for (const auto& m : messages) text += "\n  " + m;
    return invalid(text);
  }
  return std::nullopt;
}

// The entry point of `model` ("main" when there are several); null if none.
const EntryPoint* find_entry_point(const ModuleFacts& facts, spv::ExecutionModel model) {
  const EntryPoint* entry = nullptr;
  for (const auto& e : facts.entry_points) {
    if (e.model != model) continue;
    if (entry == nullptr || e.name == "main") entry = &e;
  }
  return entry;
}

// The probe ABI's workgroup: kWorkgroupSize x 1 x 1. The size in effect: the
// WorkgroupSize built-in wins over the execution modes; LocalSizeId names
// constants. Sizes that cannot be resolved here are left to the driver.
std::optional<Diagnostic> check_workgroup(const ModuleFacts& facts, const EntryPoint& entry,
                                          const ShaderSupport& support, const Invalid& invalid) {
  for (const auto& [id, ids] : facts.local_size_ids) {
    if (id == entry.id && !support.maintenance4) {
      return invalid("the LocalSizeId execution mode needs the maintenance4 feature, which the device lacks");
    }
  }
  std::optional<std::array<std::uint32_t, 3>> size;
  const auto resolve = [&facts](const std::vector<std::uint32_t>& ids) -> std::optional<std::array<std::uint32_t, 3>> {
    if (ids.size() != 3) return std::nullopt;
    const auto x = facts.constant(ids[0]), y = facts.constant(ids[1]), z = facts.constant(ids[2]);
    if (x && y && z) return std::array<std::uint32_t, 3>{*x, *y, *z};
    return std::nullopt;
  };
  for (const auto& [id, literal] : facts.local_sizes) {
    if (id == entry.id) size = literal;
  }
  for (const auto& [id, ids] : facts.local_size_ids) {
    if (id != entry.id) continue;
    if (auto resolved = resolve({ids.begin(), ids.end()})) size = resolved;
  }
  if (facts.workgroup_size_id) {
    const auto it = facts.composite_constants.find(*facts.workgroup_size_id);
    if (it != facts.composite_constants.end())
      if (auto resolved = resolve(it->second)) size = resolved;
  }
  constexpr std::array<std::uint32_t, 3> kExpected{probe_abi::kWorkgroupSize, 1, 1};
  if (size && *size != kExpected) {
    return invalid(fmt::format("entry point \"{}\" has local size {}x{}x{}; probe_abi requires {}x1x1", entry.name,
                               (*size)[0], (*size)[1], (*size)[2], probe_abi::kWorkgroupSize));
  }
  return std::nullopt;
}

// Capabilities that need a device feature: the device must offer it and the
// runner must have enabled it, or creating the module is invalid usage.
std::optional<Diagnostic> check_capabilities(const std::vector<std::uint32_t>& capabilities,
                                             const ShaderSupport& support) {
  for (const std::uint32_t capability : capabilities) {
    const spirv::CapabilityInfo* known = spirv::capability_info(static_cast<spv::Capability>(capability));
    if (!known || !known->feature) continue;
    const FeatureState state = support[*known->feature];
    if (!state.offered) {
      return make<diag::MissingFeature>(feature_name(*known->feature), known->name, support.device_name,
                                        "does not offer");
    }
    if (!state.enabled) {
      return make<diag::MissingFeature>(feature_name(*known->feature), known->name, support.device_name,
                                        "offers but the runner did not enable");
    }
  }
  return std::nullopt;
}

const char* kind_text(DescriptorKind kind) {
  switch (kind) {
    case DescriptorKind::StorageBuffer: return "a storage buffer";
    case DescriptorKind::UniformBuffer: return "a uniform buffer";
    case DescriptorKind::CombinedImageSampler: return "a combined image sampler";
    case DescriptorKind::Other: return "an image, sampler or other non-buffer descriptor";
  }
  return "a descriptor";
}

// One descriptor variable: where it is and what it is.
struct FoundDescriptor {
  std::uint32_t set = 0, binding = 0;
  DescriptorKind kind = DescriptorKind::Other;
  bool array = false;                  // An array of descriptors (of blocks, or of images).
  std::optional<std::uint32_t> block;  // The block's struct type, for a buffer.
};

// Every descriptor the module declares (variables with a set and a binding;
// the validator sees that descriptors have both).
std::vector<FoundDescriptor> descriptors_of(const ModuleFacts& facts) {
  std::vector<FoundDescriptor> out;
  for (const ResourceVariable& variable : facts.resources) {
    const auto set = facts.descriptor_sets.find(variable.id);
    const auto binding = facts.bindings.find(variable.id);
    if (set == facts.descriptor_sets.end() || binding == facts.bindings.end()) continue;
    FoundDescriptor d;
    d.set = set->second;
    d.binding = binding->second;
    // The block is the pointee itself; an array of blocks is several descriptors.
    const auto type = facts.pointee.find(variable.pointer_type);
    const bool block = type != facts.pointee.end() && facts.structs.count(type->second) != 0;
    if (variable.storage_class == spv::StorageClass::UniformConstant) {
      // An array of images points at an OpTypeArray: a kind no layout here has.
      const bool sampled = type != facts.pointee.end() && facts.sampled_images.count(type->second) != 0;
      d.kind = sampled ? DescriptorKind::CombinedImageSampler : DescriptorKind::Other;
    } else {
      const bool buffer_block =
          type != facts.pointee.end() && facts.has_decoration(type->second, spv::Decoration::BufferBlock);
      d.kind = variable.storage_class == spv::StorageClass::StorageBuffer || buffer_block
                   ? DescriptorKind::StorageBuffer
                   : DescriptorKind::UniformBuffer;
      d.array = !block;
      if (block) d.block = type->second;
    }
    out.push_back(d);
  }
  return out;
}

// Descriptors: each must be one the runner's layout has, one descriptor each;
// a pipeline that uses others is invalid, and drivers need not survive it.
// `expected` gives the layout's kind at a set and binding (nullopt: none);
// `layout` describes the layout for messages ("probe_abi, which has ...").
// The probe's layout has no images, so there a combined image sampler is
// just a non-buffer descriptor.
std::optional<Diagnostic> check_descriptors(
    const std::vector<FoundDescriptor>& found,
    const std::function<std::optional<DescriptorKind>(std::uint32_t, std::uint32_t)>& expected,
    const std::string& layout, const std::string& layout_name, bool images, const Invalid& invalid) {
  for (const FoundDescriptor& d : found) {
    const auto where = fmt::format("the descriptor at set {}, binding {}", d.set, d.binding);
    const std::optional<DescriptorKind> wanted = expected(d.set, d.binding);
    if (!wanted) return invalid(fmt::format("{} is not in {}", where, layout));
    if (d.array) {
      return invalid(
          fmt::format("{} is an array of descriptors; {} has one {} there", where, layout_name, kind_text(*wanted)));
    }
    const DescriptorKind actual =
        !images && d.kind == DescriptorKind::CombinedImageSampler ? DescriptorKind::Other : d.kind;
    if (actual != *wanted) {
      return invalid(
          fmt::format("{} is {}; {} has {} there", where, kind_text(actual), layout_name, kind_text(*wanted)));
    }
  }
  return std::nullopt;
}

// How probe_abi names a colours element type, for messages.
const char* format_text(probe_abi::ColorFormat format) {
  return format == probe_abi::ColorFormat::Float64 ? "ColorFormat::Float64 (dvec4 colors[], 32 bytes per sample)"
                                                   : "ColorFormat::Float32 (vec4 colors[], 16 bytes per sample)";
}

// The colours: a block ending in a runtime array of 4-component float
// vectors, whose width must be the format's (other shapes are left alone).
std::optional<Diagnostic> check_colors_format(const ModuleFacts& facts, const std::vector<FoundDescriptor>& found,
                                              probe_abi::ColorFormat format) {
  for (const FoundDescriptor& d : found) {
    if (d.set != 0 || d.binding != probe_abi::kColorsBinding || !d.block) continue;
    const auto block_type = facts.structs.find(*d.block);
    if (block_type == facts.structs.end() || block_type->second.empty()) continue;
    const auto array = facts.runtime_arrays.find(block_type->second.back());
    if (array == facts.runtime_arrays.end()) continue;
    const auto vector = facts.vectors.find(array->second);
    if (vector == facts.vectors.end() || vector->second.second != 4) continue;
    const auto width = facts.float_widths.find(vector->second.first);
    if (width == facts.float_widths.end() || (width->second != 32 && width->second != 64)) continue;
    const auto written = width->second == 64 ? probe_abi::ColorFormat::Float64 : probe_abi::ColorFormat::Float32;
    if (written != format) {
      return make<diag::Misuse>(fmt::format("the probe writes its colours (binding {}) as {}, but was run for {}",
                                            probe_abi::kColorsBinding, format_text(written), format_text(format)));
    }
  }
  return std::nullopt;
}

// What the probe runner's descriptor set layout has at each binding of set 0.
std::optional<DescriptorKind> probe_descriptor(std::uint32_t set, std::uint32_t binding) {
  if (set != 0) return std::nullopt;
  if (binding == probe_abi::kSamplesBinding || binding == probe_abi::kColorsBinding)
    return DescriptorKind::StorageBuffer;
  if (binding == probe_abi::kValuesBinding) return DescriptorKind::UniformBuffer;
  return std::nullopt;
}

}  // namespace

Result<ProbeShader> check_probe_spirv(const std::vector<std::uint32_t>& spirv, const ShaderSupport& support,
                                      probe_abi::ColorFormat format) {
  const Invalid invalid = [](const std::string& message) { return make<diag::ProbeSpirvInvalid>(message); };
  auto facts = walk(spirv, invalid);
  if (!facts) return facts.errors();
  if (auto error = check_version_and_validate(spirv, facts->version, support, invalid)) return *error;
  // The ABI: one GLCompute entry point ("main" when there are several) whose
  // workgroup is kWorkgroupSize x 1 x 1.
  const EntryPoint* entry = find_entry_point(*facts, spv::ExecutionModel::GLCompute);
  if (entry == nullptr) return invalid("no GLCompute entry point (is this a compute shader?)");
  if (auto error = check_workgroup(*facts, *entry, support, invalid)) return *error;
  if (auto error = check_capabilities(facts->capabilities, support)) return *error;
  // probe_abi: set 0, storage buffers at 0 and 1, the values' uniform buffer at 2.
  const auto found = descriptors_of(*facts);
  const std::string layout = fmt::format(
      "probe_abi, which has set 0 with storage buffers at bindings {} and {} and a uniform buffer at binding {}",
      probe_abi::kSamplesBinding, probe_abi::kColorsBinding, probe_abi::kValuesBinding);
  if (auto error = check_descriptors(found, probe_descriptor, layout, "probe_abi", /*images=*/false, invalid))
    return *error;
  if (auto error = check_colors_format(*facts, found, format)) return *error;
  return ProbeShader{entry->name, std::move(facts->capabilities)};
}

Result<GraphicsShader> check_graphics_spirv(const std::vector<std::uint32_t>& spirv, const ShaderSupport& support,
                                            GraphicsStage stage, const std::vector<LayoutDescriptor>& layout) {
  const char* stage_text = stage == GraphicsStage::Vertex ? "vertex" : "fragment";
  const Invalid invalid = [stage_text](const std::string& message) {
    return make<diag::GraphicsSpirvInvalid>(stage_text, message);
  };
  auto facts = walk(spirv, invalid);
  if (!facts) return facts.errors();
  if (auto error = check_version_and_validate(spirv, facts->version, support, invalid)) return *error;
  const spv::ExecutionModel model =
      stage == GraphicsStage::Vertex ? spv::ExecutionModel::Vertex : spv::ExecutionModel::Fragment;
  const EntryPoint* entry = find_entry_point(*facts, model);
  if (entry == nullptr)
    return invalid(fmt::format("no {} entry point (is this a {} shader?)",
                               stage == GraphicsStage::Vertex ? "Vertex" : "Fragment", stage_text));
  if (auto error = check_capabilities(facts->capabilities, support)) return *error;
  std::string described;
  for (const auto& d : layout)
    described +=
        fmt::format("{}{} at set {}, binding {}", described.empty() ? "" : "; ", kind_text(d.kind), d.set, d.binding);
  const auto expected = [&layout](std::uint32_t set, std::uint32_t binding) -> std::optional<DescriptorKind> {
    for (const auto& d : layout)
      if (d.set == set && d.binding == binding) return d.kind;
    return std::nullopt;
  };
  const std::string text =
      fmt::format("the renderer's layout, which has {}", described.empty() ? "no descriptors" : described);
  if (auto error = check_descriptors(descriptors_of(*facts), expected, text, "the renderer's layout",
                                     /*images=*/true, invalid))
    return *error;
  return GraphicsShader{entry->name, std::move(facts->capabilities)};
}

}  // namespace phongc::run_detail
