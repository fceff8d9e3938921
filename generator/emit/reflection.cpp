#include "emit/reflection.h"

#include <nlohmann/json.hpp>

#include "common/shader_interface.h"
#include "emit/interface.h"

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

ordered_json variables_json(const std::vector<si::Variable>& variables) {
  ordered_json out = ordered_json::array();
  for (const auto& v : variables)
    out.push_back({{"location", v.location}, {"name", v.name}, {"type", v.glsl_type}, {"format", v.format}});
  return out;
}

}  // namespace

std::string emit_reflection(const Plan& plan, ShaderStage stage) {
  const StageInterface i = stage_interface(plan, stage);
  ordered_json j;
  j["stage"] = stage_name(stage);
  j["entry_point"] = "main";
  j["descriptors"] = ordered_json::array();
  const Descriptor* values = nullptr;
  for (const auto& d : i.descriptors) {
    ordered_json e{{"set", d.set}, {"binding", d.binding}, {"type", descriptor_type_name(d.type)}, {"name", d.name}};
    if (d.type == DescriptorType::UniformBuffer) e["size"] = d.size;
    j["descriptors"].push_back(e);
    if (d.set == si::kMaterialSet && d.binding == si::kValuesBinding && d.type == DescriptorType::UniformBuffer)
      values = &d;
  }
  j["push_constants"] = ordered_json::array();
  for (const auto& p : i.push_constants)
    j["push_constants"].push_back(
        {{"name", p.name}, {"offset", p.offset}, {"size", p.size}, {"members", block_members_json(p.members)}});
  if (stage == ShaderStage::Vertex) j["vertex_inputs"] = variables_json(i.inputs);
  if (stage == ShaderStage::Fragment) j["fragment_outputs"] = variables_json(i.outputs);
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
