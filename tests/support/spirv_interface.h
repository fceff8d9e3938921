#pragma once
// A SPIR-V module's stage interface, read with spirv/module.h (SPIRV-Tools'
// spvBinaryParse, the enumerants of spirv-headers): every Input and Output variable with
// its location, type and interpolation decorations; and the comparison a
// Vulkan pipeline needs between one stage's outputs and the next one's inputs.
// For tests: independent of how phongc emitted the modules.
#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "spirv/module.h"

namespace phongc::test {

struct InterfaceVariable {
  std::string name;  // OpName, for messages only.
  std::uint32_t location = 0;
  std::uint32_t component = 0;
  std::string type;  // e.g. "vec3<f32>", "f64", "vec2<f32>[4]".
  bool flat = false;
  bool no_perspective = false;
  bool centroid = false;
  bool sample = false;
  bool patch = false;

  std::string decorations() const {
    std::string out;
    if (flat) out += " Flat";
    if (no_perspective) out += " NoPerspective";
    if (centroid) out += " Centroid";
    if (sample) out += " Sample";
    if (patch) out += " Patch";
    return out.empty() ? " (none)" : out;
  }
};

struct ModuleInterface {
  std::vector<InterfaceVariable> inputs;   // User inputs (with a Location), by location.
  std::vector<InterfaceVariable> outputs;  // User outputs (with a Location), by location.
  std::vector<std::string> builtins;       // Inputs and outputs that are (or hold) built-ins.
  std::string error;                       // Not empty when the module could not be read.
};

namespace detail {

struct Reader {
  std::map<std::uint32_t, std::string> names;
  std::map<std::uint32_t, std::vector<std::pair<spv::Decoration, std::vector<std::uint32_t>>>> decorations;
  std::set<std::uint32_t> structs_with_builtins;
  // Types: opcode and operand words (after the result id).
  std::map<std::uint32_t, std::pair<spv::Op, std::vector<std::uint32_t>>> types;
  std::map<std::uint32_t, std::uint32_t> constants;  // 32-bit integer constants, for array lengths.
  std::vector<std::pair<std::uint32_t, std::pair<std::uint32_t, spv::StorageClass>>> variables;  // id, (type, class)
  std::string error;

  std::string describe(std::uint32_t id, int depth = 0) const {
    const auto it = types.find(id);
    if (it == types.end() || depth > 16) return "?" + std::to_string(id);
    const auto& [op, w] = it->second;
    switch (op) {
      case spv::Op::OpTypeBool: return "bool";
      case spv::Op::OpTypeFloat: return "f" + std::to_string(w.at(0));
      case spv::Op::OpTypeInt: return (w.at(1) ? "i" : "u") + std::to_string(w.at(0));
      case spv::Op::OpTypeVector: return "vec" + std::to_string(w.at(1)) + "<" + describe(w.at(0), depth + 1) + ">";
      case spv::Op::OpTypeMatrix: return "mat" + std::to_string(w.at(1)) + "<" + describe(w.at(0), depth + 1) + ">";
      case spv::Op::OpTypeArray: {
        const auto length = constants.find(w.at(1));
        return describe(w.at(0), depth + 1) + "[" + (length == constants.end() ? "?" : std::to_string(length->second)) +
               "]";
      }
      case spv::Op::OpTypeRuntimeArray: return describe(w.at(0), depth + 1) + "[]";
      case spv::Op::OpTypeStruct: {
        std::string out = "struct{";
        for (std::size_t i = 0; i < w.size(); ++i) out += (i ? "," : "") + describe(w[i], depth + 1);
        return out + "}";
      }
      case spv::Op::OpTypePointer: return describe(w.at(1), depth + 1);
      default: return "op" + std::to_string(static_cast<std::uint32_t>(op));
    }
  }

  // The type id a pointer points to, through arrays, for the built-in check.
  std::uint32_t innermost(std::uint32_t id) const {
    for (int i = 0; i < 16; ++i) {
      const auto it = types.find(id);
      if (it == types.end()) return id;
      const auto& [op, w] = it->second;
      if (op == spv::Op::OpTypePointer) id = w.at(1);
      else if (op == spv::Op::OpTypeArray || op == spv::Op::OpTypeRuntimeArray) id = w.at(0);
      else return id;
    }
    return id;
  }
};

// Records one instruction; the operand numbers count the result type and id.
inline void record(Reader& r, const spirv::Instruction& in) {
  switch (in.opcode) {
    case spv::Op::OpName: r.names[in.word(0)] = in.string(1); break;
    case spv::Op::OpDecorate:
      r.decorations[in.word(0)].push_back({static_cast<spv::Decoration>(in.word(1)), in.words_from(2)});
      break;
    case spv::Op::OpMemberDecorate:
      if (static_cast<spv::Decoration>(in.word(2)) == spv::Decoration::BuiltIn)
        r.structs_with_builtins.insert(in.word(0));
      break;
    case spv::Op::OpTypeBool:
    case spv::Op::OpTypeFloat:
    case spv::Op::OpTypeInt:
    case spv::Op::OpTypeVector:
    case spv::Op::OpTypeMatrix:
    case spv::Op::OpTypeArray:
    case spv::Op::OpTypeRuntimeArray:
    case spv::Op::OpTypeStruct:
    case spv::Op::OpTypePointer: r.types[in.word(0)] = {in.opcode, in.words_from(1)}; break;
    case spv::Op::OpConstant:
      if (in.operands.at(2).word_count == 1) r.constants[in.word(1)] = in.word(2);
      break;
    case spv::Op::OpVariable: {
      const auto storage = static_cast<spv::StorageClass>(in.word(2));
      if (storage == spv::StorageClass::Input || storage == spv::StorageClass::Output)
        r.variables.push_back({in.word(1), {in.word(0), storage}});
      break;
    }
    default: break;
  }
}

}  // namespace detail

inline ModuleInterface read_interface(const std::vector<std::uint32_t>& spirv) {
  detail::Reader reader;
  ModuleInterface out;
  const auto module = spirv::read_module(spirv);
  if (!module) {
    out.error = format(module.errors());
    return out;
  }
  for (const spirv::Instruction& instruction : module->instructions) detail::record(reader, instruction);

  for (const auto& [id, info] : reader.variables) {
    const auto& [pointer, storage] = info;
    InterfaceVariable v;
    v.name = reader.names.count(id) ? reader.names.at(id) : "%" + std::to_string(id);
    v.type = reader.describe(pointer);
    bool builtin = reader.structs_with_builtins.count(reader.innermost(pointer)) != 0;
    std::optional<std::uint32_t> location;
    if (const auto d = reader.decorations.find(id); d != reader.decorations.end()) {
      for (const auto& [decoration, literals] : d->second) {
        switch (decoration) {
          case spv::Decoration::Location: location = literals.at(0); break;
          case spv::Decoration::Component: v.component = literals.at(0); break;
          case spv::Decoration::Flat: v.flat = true; break;
          case spv::Decoration::NoPerspective: v.no_perspective = true; break;
          case spv::Decoration::Centroid: v.centroid = true; break;
          case spv::Decoration::Sample: v.sample = true; break;
          case spv::Decoration::Patch: v.patch = true; break;
          case spv::Decoration::BuiltIn: builtin = true; break;
          default: break;
        }
      }
    }
    if (builtin) {
      out.builtins.push_back(v.name);
      continue;
    }
    if (!location) {
      out.error += "interface variable " + v.name + " has no Location; ";
      continue;
    }
    v.location = *location;
    (storage == spv::StorageClass::Input ? out.inputs : out.outputs).push_back(v);
  }
  auto by_location = [](const InterfaceVariable& a, const InterfaceVariable& b) {
    return a.location != b.location ? a.location < b.location : a.component < b.component;
  };
  std::sort(out.inputs.begin(), out.inputs.end(), by_location);
  std::sort(out.outputs.begin(), out.outputs.end(), by_location);
  return out;
}

// What does not match between `producer`'s outputs and `consumer`'s inputs:
// every input must meet an output at its location and component with the same
// type and the same Flat, NoPerspective, Centroid, Sample and Patch
// decorations. With `exact`, every output must also meet an input (Vulkan
// allows an output no later stage reads; the optimiser removes inputs a
// shader never reads, so only the unoptimised pair is compared exactly).
// Empty when they match.
inline std::vector<std::string> interface_mismatches(const ModuleInterface& producer, const ModuleInterface& consumer,
                                                     bool exact) {
  std::vector<std::string> out;
  if (!producer.error.empty()) out.push_back("producer: " + producer.error);
  if (!consumer.error.empty()) out.push_back("consumer: " + consumer.error);
  auto find = [](const std::vector<InterfaceVariable>& list, const InterfaceVariable& v) -> const InterfaceVariable* {
    for (const auto& x : list)
      if (x.location == v.location && x.component == v.component) return &x;
    return nullptr;
  };
  for (const auto& in : consumer.inputs) {
    const InterfaceVariable* o = find(producer.outputs, in);
    const std::string where = "location " + std::to_string(in.location) + " component " + std::to_string(in.component);
    if (!o) {
      out.push_back("input " + in.name + " at " + where + " has no output");
      continue;
    }
    if (o->type != in.type)
      out.push_back(where + ": output " + o->name + " is " + o->type + ", input " + in.name + " is " + in.type);
    if (o->decorations() != in.decorations())
      out.push_back(where + ": output " + o->name + " is decorated" + o->decorations() + ", input " + in.name +
                    " is decorated" + in.decorations());
  }
  if (exact)
    for (const auto& o : producer.outputs)
      if (!find(consumer.inputs, o))
        out.push_back("output " + o.name + " at location " + std::to_string(o.location) + " has no input");
  return out;
}

}  // namespace phongc::test
