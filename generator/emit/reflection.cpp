#include "emit/reflection.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <utility>

#include "common/shader_interface.h"
#include "emit/interface.h"
#include "spirv/capabilities.h"
#include "spirv/module.h"

namespace phongc {
namespace {

using nlohmann::ordered_json;
namespace si = shader_interface;

ordered_json member_json(const UniformMember& m) {
  ordered_json j{{"name", m.name}, {"type", m.type}, {"offset", m.offset}, {"size", m.size}};
  if (m.array_count) {
    j["array_count"] = m.array_count;
    j["array_stride"] = m.array_stride;
  }
  if (!m.fields.empty()) {
    j["members"] = ordered_json::array();
    for (const auto& f : m.fields) j["members"].push_back(member_json(f));
  }
  return j;
}

ordered_json values_block_json(const UniformBlock& block) {
  ordered_json members = ordered_json::array();
  for (const auto& m : block.members) members.push_back(member_json(m));
  return ordered_json{{"block", si::kValuesBlockName},
                      {"set", si::kMaterialSet},
                      {"binding", si::kValuesBinding},
                      {"size", block.size},
                      {"members", members}};
}

ordered_json block_members_json(const std::vector<si::BlockMember>& members) {
  ordered_json out = ordered_json::array();
  for (const auto& m : members) {
    ordered_json j{{"name", m.name}, {"type", m.glsl_type}, {"offset", m.offset}, {"size", m.size}};
    if (m.matrix_stride) {
      j["matrix_stride"] = m.matrix_stride;
      j["matrix_layout"] = "column_major";
    }
    out.push_back(j);
  }
  return out;
}

// A stage variable's interpolation ("smooth", "flat", "noperspective") by
// its storage class (Input, Output) and location.
using Interpolation = std::map<std::pair<spv::StorageClass, std::uint32_t>, std::string_view>;

// What only the compiled module says: the capabilities and extensions it
// declares (what the optimiser left), and how its stage variables are
// interpolated (glslang decorates them from the GLSL's qualifiers).
struct ModuleFacts {
  std::vector<spv::Capability> capabilities;
  std::vector<std::string> extensions;
  Interpolation interpolation;
};

std::string_view interpolation_of(spv::Decoration decoration) {
  switch (decoration) {
    case spv::Decoration::Flat: return "flat";
    case spv::Decoration::NoPerspective: return "noperspective";
    default: return {};
  }
}

ModuleFacts module_facts(const spirv::Module& module) {
  ModuleFacts facts{module.capabilities(), module.extensions(), {}};
  std::map<std::uint32_t, std::uint32_t> locations;          // variable id -> Location
  std::map<std::uint32_t, std::string_view> interpolations;  // variable id -> flat, noperspective
  std::vector<std::pair<std::uint32_t, spv::StorageClass>> variables;
  for (const spirv::Instruction& in : module.instructions) {
    if (in.opcode == spv::Op::OpDecorate) {
      const auto decoration = static_cast<spv::Decoration>(in.word(1));
      if (decoration == spv::Decoration::Location) locations[in.word(0)] = in.word(2);
      if (!interpolation_of(decoration).empty()) interpolations[in.word(0)] = interpolation_of(decoration);
    } else if (in.opcode == spv::Op::OpVariable) {
      variables.push_back({in.word(1), static_cast<spv::StorageClass>(in.word(2))});
    }
  }
  for (const auto& [id, storage_class] : variables) {
    const auto location = locations.find(id);
    if (location == locations.end()) continue;  // A built-in, or not a stage variable.
    const auto decorated = interpolations.find(id);
    facts.interpolation[{storage_class, location->second}] =
        decorated == interpolations.end() ? std::string_view("smooth") : decorated->second;
  }
  return facts;
}

// Each capability with the device feature it needs: where a renderer finds
// it, the extension that brought it and the Vulkan version it is core in.
ordered_json capabilities_json(const std::vector<spv::Capability>& capabilities) {
  ordered_json out = ordered_json::array();
  for (const spv::Capability capability : capabilities) {
    const spirv::CapabilityInfo* info = spirv::capability_info(capability);
    // One the table does not name (phongc emits none) by its number.
    const std::string name = info ? info->name : fmt::format("{}", static_cast<unsigned>(capability));
    ordered_json c{{"capability", name}, {"feature", nullptr}};
    if (info && info->feature) {
      const spirv::FeatureInfo& f = spirv::feature_info(*info->feature);
      c["feature"] = {{"name", f.member},
                      {"struct", f.feature_struct},
                      {"extension", f.extension ? ordered_json(f.extension) : ordered_json(nullptr)},
                      {"core_version", f.core_version},
                      {"core_struct", f.core_struct ? ordered_json(f.core_struct) : ordered_json(nullptr)}};
    }
    out.push_back(c);
  }
  return out;
}

ordered_json variable_json(const si::Variable& v) {
  return {{"location", v.location}, {"name", v.name}, {"type", v.glsl_type}, {"format", v.format}};
}

ordered_json variables_json(const std::vector<si::Variable>& variables) {
  ordered_json out = ordered_json::array();
  for (const auto& v : variables) out.push_back(variable_json(v));
  return out;
}

// The varyings of `variables` the module declares in `storage_class`, with
// their interpolation. One the optimiser removed is left out: the module
// does not read it (ambient_only's fragment shader reads none, sun_diffuse's
// only the normal), and the vertex shader's output at its location is unused.
ordered_json varyings_json(const std::vector<si::Variable>& variables, const Interpolation& interpolation,
                           spv::StorageClass storage_class) {
  ordered_json out = ordered_json::array();
  for (const auto& v : variables) {
    const auto declared = interpolation.find({storage_class, v.location});
    if (declared == interpolation.end()) continue;
    ordered_json j = variable_json(v);
    j["interpolation"] = declared->second;
    out.push_back(j);
  }
  return out;
}

ordered_json descriptor_json(const Descriptor& d) {
  ordered_json e{{"set", d.set}, {"binding", d.binding}, {"type", descriptor_type_name(d.type)}, {"name", d.name}};
  if (d.type == DescriptorType::UniformBuffer) e["size"] = d.size;
  e["count"] = d.count;
  if (!d.image_dimension.empty()) e["image_dimension"] = d.image_dimension;
  return e;
}

// The stages of the pipeline a module belongs to: the graphics pipeline's
// vertex and fragment shaders, or the probe alone.
std::vector<ShaderStage> pipeline_stages(ShaderStage stage) {
  if (stage == ShaderStage::Compute) return {ShaderStage::Compute};
  return {ShaderStage::Vertex, ShaderStage::Fragment};
}

// Every set that pipeline's layout needs, 0 to the highest either stage
// uses: Vulkan numbers a layout's sets from 0, so a set no stage binds still
// needs a layout with no bindings (a baked untextured scene's set 0, before
// the transform block's set 1).
ordered_json pipeline_layout_json(const Plan& plan, ShaderStage stage) {
  struct Binding {
    const Descriptor* descriptor = nullptr;
    ordered_json stages = ordered_json::array();
  };
  std::vector<StageInterface> interfaces;
  for (const ShaderStage s : pipeline_stages(stage)) interfaces.push_back(stage_interface(plan, s));
  std::map<std::uint32_t, std::map<std::uint32_t, Binding>> sets;
  for (const StageInterface& i : interfaces)
    for (const Descriptor& d : i.descriptors) {
      Binding& b = sets[d.set][d.binding];
      b.descriptor = &d;
      b.stages.push_back(stage_name(i.stage));
    }
  ordered_json stages = ordered_json::array();
  for (const StageInterface& i : interfaces) stages.push_back(stage_name(i.stage));
  ordered_json out_sets = ordered_json::array();
  const std::uint32_t set_count = sets.empty() ? 0 : sets.rbegin()->first + 1;
  for (std::uint32_t set = 0; set < set_count; ++set) {
    ordered_json bindings = ordered_json::array();
    for (const auto& [binding, b] : sets[set]) {
      ordered_json e = descriptor_json(*b.descriptor);
      e.erase("set");
      e["stages"] = b.stages;
      bindings.push_back(e);
    }
    ordered_json entry{{"set", set}, {"empty", bindings.empty()}, {"bindings", bindings}};
    if (bindings.empty()) {
      const auto& [next_set, next_bindings] = *sets.upper_bound(set);
      entry["note"] = fmt::format(
          "No stage binds set {0}, yet the pipeline layout needs it: Vulkan numbers a layout's sets from 0 and set {1} "
          "holds {2}. Give it a descriptor set layout with no bindings.",
          set, next_set, next_bindings.begin()->second.descriptor->name);
    }
    out_sets.push_back(entry);
  }
  return {{"stages", stages}, {"sets", out_sets}};
}

}  // namespace

Result<std::string> emit_reflection(const Plan& plan, ShaderStage stage, std::span<const std::uint32_t> spirv) {
  const auto module = spirv::read_module(spirv);
  if (!module) return module.errors();
  const ModuleFacts facts = module_facts(*module);
  const StageInterface i = stage_interface(plan, stage);
  ordered_json j;
  j["stage"] = stage_name(stage);
  j["entry_point"] = "main";
  j["capabilities"] = capabilities_json(facts.capabilities);
  j["extensions"] = facts.extensions;
  j["descriptors"] = ordered_json::array();
  const Descriptor* values = nullptr;
  for (const auto& d : i.descriptors) {
    j["descriptors"].push_back(descriptor_json(d));
    if (d.set == si::kMaterialSet && d.binding == si::kValuesBinding && d.type == DescriptorType::UniformBuffer)
      values = &d;
  }
  j["pipeline_layout"] = pipeline_layout_json(plan, stage);
  j["push_constants"] = ordered_json::array();
  for (const auto& p : i.push_constants)
    j["push_constants"].push_back(
        {{"name", p.name}, {"offset", p.offset}, {"size", p.size}, {"members", block_members_json(p.members)}});
  if (stage == ShaderStage::Vertex) {
    j["vertex_inputs"] = variables_json(i.inputs);
    j["vertex_outputs"] = varyings_json(i.outputs, facts.interpolation, spv::StorageClass::Output);
  }
  if (stage == ShaderStage::Fragment) {
    j["fragment_inputs"] = varyings_json(i.inputs, facts.interpolation, spv::StorageClass::Input);
    j["fragment_outputs"] = variables_json(i.outputs);
  }
  j["values_block"] = values ? values_block_json(plan.block) : ordered_json(nullptr);
  if (stage == ShaderStage::Vertex)
    j["transform_block"] = {
        {"block", si::kTransformBlockName},
        {"set", si::kTransformSet},
        {"binding", si::kTransformBinding},
        {"size", si::kTransformBlockSize},
        {"members", block_members_json({si::kTransformMembers.begin(), si::kTransformMembers.end()})}};
  // The values block's own fields at the top level, as --reflection wrote
  // them when it described only that block: readers of that format keep working.
  if (values) {
    const ordered_json block = j["values_block"];  // A copy: inserting into j moves its members.
    for (const auto& [key, value] : block.items()) j[key] = value;
  } else {
    j["block"] = nullptr;
  }
  return j.dump(2) + "\n";
}

}  // namespace phongc
