#include "emit/emit.h"

#include <fmt/format.h>

#include <cmath>

#include <kainjow/mustache.hpp>

#include "common/probe_abi.h"
#include "common/shader_interface.h"
#include "emit/glsl_literal.h"
#include "emit/interface.h"
#include "emit/print_graph.h"
#include "emit/templates.h"

namespace phongc {
namespace {

using kainjow::mustache::data;
using kainjow::mustache::mustache;

// The templates' shells (version, interface, bindings, main, the library
// functions) around the lighting functions printed from the operation graph.
class Emitter {
 public:
  Emitter(const Plan& plan, const graph::Program& program, ShaderStage stage, FragmentVariant variant)
      : plan_(plan), stage_(stage), variant_(variant), program_(program) {}

  data root() const {
    data root;
    root.set("takes_texel", plan_.takes_texel());
    set_interface(root);
    const bool fp16 = plan_.precision == Precision::Fp16;
    root.set("fp16", fp16);
    // The lowest GLSL version with what the shader uses: 4.50 for the
    // float16 built-ins (glslang has them from 4.50 on), else 4.30, the
    // first with compute shaders; the vertex shader is fp32 in every tier.
    // glslang's start-up builds the built-in symbol tables of every stage
    // its version has, so the lower version also builds faster (docs/command-line.md).
    root.set("glsl_version", fp16 && stage_ != ShaderStage::Vertex ? "450" : "430");
    // The library functions the graph's operations call.
    using graph::Op;
    using graph::Width;
    root.set("fp64_pow", program_.uses(Op::Pow, Width::Binary64) || program_.uses(Op::Exp, Width::Binary64));
    root.set("stable_power", program_.uses(Op::Log1p));
    // phongc_log1p in the width its calls compute in: fp64's own log is
    // accurate near 1, so only fp16 and fp32 take the series.
    const LiteralType log1p = literal_type(program_.width_of(Op::Log1p).value_or(graph::Width::Binary32));
    root.set("log1p_series", log1p != LiteralType::Double);
    root.set("sixteenth", glsl_literal(0.0625, log1p));
    for (int k = 2; k <= 8; ++k) root.set(fmt::format("c{}", k), glsl_literal((k % 2 == 0 ? -1.0 : 1.0) / k, log1p));
    root.set("log", log1p == LiteralType::Double ? "phongc_log64" : "log");
    root.set("r1", glsl_literal(1, log1p));
    root.set("r0", glsl_literal(0, log1p));
    root.set("compensated", program_.compensated());
    // Types: geometry (directions, dot products, the specular power) and
    // sums (I and the constants).
    root.set("real", std::string(scalar_type(log1p)));
    // I and the constants it sums (fp32 even for fp16): phongc_add's type and the probe's output.
    const LiteralType sums = literal_type(program_.functions[static_cast<std::size_t>(program_.illumination)].width);
    root.set("type", std::string(plan_.scalar ? scalar_type(sums) : vector_type(sums)));
    root.set("out4", sums == LiteralType::Double ? "dvec4" : "vec4");
    root.set("block", block());
    root.set("utilities", print_functions(program_, 0, program_.utilities));
    root.set("lighting_functions", print_functions(program_, program_.utilities, program_.functions.size()));

    root.set("workgroup_size", std::to_string(probe_abi::kWorkgroupSize));
    root.set("samples_binding", std::to_string(probe_abi::kSamplesBinding));
    root.set("colors_binding", std::to_string(probe_abi::kColorsBinding));
    root.set("samples_block", std::string(probe_abi::kSamplesBlockName));
    root.set("colors_block", std::string(probe_abi::kColorsBlockName));
    root.set("push_constants_block", std::string(probe_abi::kPushConstantsName));
    root.set("lighting", partial(templates::lighting));
    return root;
  }

 private:
  static data variables(const std::vector<shader_interface::Variable>& list) {
    data out{data::type::list};
    for (const auto& v : list) {
      data d;
      d.set("location", std::to_string(v.location));
      d.set("type", std::string(v.glsl_type));
      d.set("name", std::string(v.name));
      out.push_back(d);
    }
    return out;
  }

  // The capture variant's statements: each capture output is its varying,
  // widened to vec4 with zeros.
  static data captures(const std::vector<shader_interface::Variable>& outputs) {
    namespace si = shader_interface;
    data out{data::type::list};
    for (const auto& v : outputs) {
      std::string value;
      if (v.name == si::kCapturePosition.name) value = fmt::format("vec4({}, 0.0)", si::kPositionVarying.name);
      else if (v.name == si::kCaptureNormal.name) value = fmt::format("vec4({}, 0.0)", si::kNormalVarying.name);
      else if (v.name == si::kCaptureUv.name) value = fmt::format("vec4({}, 0.0, 0.0)", si::kUvVarying.name);
      else continue;
      data d;
      d.set("name", std::string(v.name));
      d.set("value", value);
      out.push_back(d);
    }
    return out;
  }

  // The stage's declarations and the names its code uses, all from
  // emit/interface.h and common/shader_interface.h.
  void set_interface(data& root) const {
    namespace si = shader_interface;
    const StageInterface i = stage_interface(plan_, stage_, variant_);
    root.set("inputs", variables(i.inputs));
    root.set("outputs", variables(i.outputs));
    root.set("captures", captures(i.outputs));
    root.set("position_attribute", std::string(si::kPositionAttribute.name));
    root.set("normal_attribute", std::string(si::kNormalAttribute.name));
    root.set("uv_attribute", std::string(si::kUvAttribute.name));
    root.set("position_varying", std::string(si::kPositionVarying.name));
    root.set("normal_varying", std::string(si::kNormalVarying.name));
    root.set("uv_varying", std::string(si::kUvVarying.name));
    root.set("frag_color", std::string(si::kFragColor.name));
    root.set("material_set", std::to_string(si::kMaterialSet));
    root.set("texture_binding", std::to_string(plan_.texture_binding));
    root.set("texture_name", std::string(si::kTextureName));
    root.set("values_block", std::string(si::kValuesBlockName));
    root.set("transform_set", std::to_string(si::kTransformSet));
    root.set("transform_binding", std::to_string(si::kTransformBinding));
    root.set("transform_block", std::string(si::kTransformBlockName));
    data members{data::type::list};
    for (const auto& m : si::kTransformMembers) {
      data d;
      d.set("type", std::string(m.glsl_type));
      d.set("name", std::string(m.name));
      members.push_back(d);
    }
    root.set("transform_members", members);
    root.set("model", std::string(si::kTransformMembers[0].name));
    root.set("normal_matrix", std::string(si::kTransformMembers[1].name));
    root.set("view_projection", std::string(si::kTransformMembers[2].name));
  }

  static data partial(std::string_view text) {
    return kainjow::mustache::partial([text] { return std::string(text); });
  }

  data block() const {
    if (plan_.block.empty()) return data(false);
    data block;
    block.set("set", std::to_string(shader_interface::kMaterialSet));
    block.set("binding", std::to_string(shader_interface::kValuesBinding));
    data structs{data::type::list};
    data members{data::type::list};
    for (const auto& m : plan_.block.members) {
      data member;
      member.set("type", m.type);
      member.set("name", m.name);
      member.set("dimension", m.array_count ? fmt::format("[{}]", m.array_count) : std::string());
      members.push_back(member);
      if (m.fields.empty()) continue;
      data fields{data::type::list};
      for (const auto& f : m.fields) {
        data field;
        field.set("field", f.name);
        fields.push_back(field);
      }
      data s;
      s.set("name", m.type);
      s.set("fields", fields);
      structs.push_back(s);
    }
    block.set("structs", structs);
    block.set("members", members);
    return block;
  }

  const Plan& plan_;
  const ShaderStage stage_;
  const FragmentVariant variant_;
  const graph::Program& program_;  // What the lighting computes: the functions printed from it.
};

// Mustache leaves a blank line where a section tag stood on its own line
// inside a partial or an empty section; this keeps one blank line at most
// and none just inside braces, so generated/ reads like written code.
std::string tidy_blank_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  auto blank = [](const std::string& line) { return line.find_first_not_of(' ') == std::string::npos; };
  auto opens = [](const std::string& line) { return !line.empty() && line.back() == '{'; };
  auto closes = [](const std::string& line) {
    const auto first = line.find_first_not_of(' ');
    return first != std::string::npos && line[first] == '}';
  };
  std::vector<std::string> kept;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (blank(lines[i])) {
      std::size_t next = i + 1;
      while (next < lines.size() && blank(lines[next])) ++next;
      const bool after_open = !kept.empty() && opens(kept.back());
      const bool before_close = next < lines.size() && closes(lines[next]);
      if (kept.empty() || after_open || before_close || next == lines.size()) {
        i = next - 1;
        continue;
      }
      kept.emplace_back();
      i = next - 1;
      continue;
    }
    kept.push_back(lines[i]);
  }
  std::string out;
  for (const auto& line : kept) out += line + "\n";
  return out;
}

}  // namespace

Result<std::string> emit_glsl(const Plan& plan, const graph::Program& program, ShaderStage stage,
                              FragmentVariant variant) {
  if (variant == FragmentVariant::Capture && stage != ShaderStage::Fragment)
    return make<diag::Misuse>(
        fmt::format("the capture variant is a fragment shader's, not a {} shader's", stage_name(stage)));
  const std::string_view text = stage == ShaderStage::Fragment ? templates::fragment
                                : stage == ShaderStage::Vertex ? templates::vertex
                                                               : templates::probe;
  mustache tmpl{std::string(text)};
  // The values are GLSL made here, never scene text: nothing to escape.
  tmpl.set_custom_escape([](const std::string& text) { return text; });
  if (!tmpl.is_valid()) return make<diag::TemplateFailed>("invalid template", tmpl.error_message());
  std::string glsl = tmpl.render(Emitter(plan, program, stage, variant).root());
  if (!tmpl.is_valid()) return make<diag::TemplateFailed>("template rendering failed", tmpl.error_message());
  return tidy_blank_lines(glsl);
}

}  // namespace phongc
