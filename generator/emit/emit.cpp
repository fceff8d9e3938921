#include "emit/emit.h"

#include <fmt/format.h>

#include <cmath>

#include <kainjow/mustache.hpp>

#include "common/probe_abi.h"
#include "emit/glsl_literal.h"
#include "emit/templates.h"

namespace phongc {
namespace {

using kainjow::mustache::data;
using kainjow::mustache::mustache;

// Small const emit functions, each returning one GLSL expression or block
// (Filament's CodeGenerator style); the templates arrange them.
class Emitter {
 public:
  explicit Emitter(const Plan& plan) : plan_(plan) {}

  data root() const {
    data root;
    const bool texel = plan_.color_source == ColorSource::Texture || plan_.color_source == ColorSource::Flagged;
    root.set("takes_texel", texel);
    root.set("texture_binding", std::to_string(plan_.texture_binding));
    root.set("scalar", plan_.scalar);
    root.set("type", plan_.scalar ? "float" : "vec3");
    root.set("zero", plan_.scalar ? "0.0" : "vec3(0.0)");
    root.set("ambient", plan_.ambient ? term(*plan_.ambient, "values", "ambient") : (plan_.scalar ? "0.0" : "vec3(0.0)"));
    root.set("needs_view", plan_.needs_view());
    root.set("camera", plan_.camera_in_block ? "values.camera.xyz" : glsl_vec3(plan_.camera));
    root.set("specular_factor", plan_.specular_power != SpecularPower::One);
    root.set("power", power());
    root.set("color_texture", plan_.color_source == ColorSource::Texture);
    root.set("color_uniform", plan_.color_source == ColorSource::Uniform);
    root.set("color_flagged", plan_.color_source == ColorSource::Flagged);
    root.set("color_constant",
             plan_.color_source == ColorSource::Folded || plan_.color_source == ColorSource::Unused);
    root.set("texel_flag", std::to_string(kFlagMultiplyByTexel));
    root.set("color_flag", std::to_string(kFlagMultiplyByColor));
    root.set("specular_guard", plan_.specular_flagged
                                   ? fmt::format("if ((values.flags & {}u) != 0u) ", kFlagSpecular)
                                   : std::string());
    root.set("block", block());
    set_lights(root);

    root.set("workgroup_size", std::to_string(probe_abi::kWorkgroupSize));
    root.set("samples_binding", std::to_string(probe_abi::kSamplesBinding));
    root.set("colors_binding", std::to_string(probe_abi::kColorsBinding));
    root.set("lighting", partial(templates::lighting));
    root.set("directional_light", partial(templates::directional_light));
    root.set("point_light", partial(templates::point_light));
    return root;
  }

 private:
  static data partial(std::string_view text) {
    return kainjow::mustache::partial([text] { return std::string(text); });
  }

  std::string constant(const Rgb& value) const {
    return plan_.scalar ? glsl_float(value[0]) : glsl_vec3(value);
  }

  // The term's baked constant times its run-time factors; `light` names the
  // block member holding the light's intensity (`field` of it).
  std::string term(const Term& t, const std::string& light, const std::string& field) const {
    std::vector<std::string> factors;
    const bool unit = t.constant == Rgb{1, 1, 1};
    if (!unit || (!t.times_material && !t.times_light)) factors.push_back(constant(t.constant));
    if (t.times_material) factors.push_back("values.material_" + field + ".rgb");
    if (t.times_light) factors.push_back(light + "." + field + ".rgb");
    return fmt::format("{}", fmt::join(factors, " * "));
  }

  data optional_term(const std::optional<Term>& t, const std::string& light, const std::string& field) const {
    if (!t) return data(false);
    data section;
    section.set("value", term(*t, light, field));
    return section;
  }

  // The specular power's statements, after `float x = max(dot(R, V), 0.0);`.
  std::string power() const {
    switch (plan_.specular_power) {
      case SpecularPower::One: return {};
      case SpecularPower::Linear: return "    return x;";
      case SpecularPower::Pow: return fmt::format("    return pow(x, {});", glsl_float(plan_.shininess));
      case SpecularPower::Uniform:
        // pow(0, 0) is undefined in Vulkan (lavapipe returns 0); the model says 1.
        return "    return values.shininess == 0.0 ? 1.0 : pow(x, values.shininess);";
      case SpecularPower::Chain: return chain(static_cast<unsigned long>(plan_.shininess));
    }
    return {};
  }

  // x^n by repeated squaring: x2 = x*x, x4 = x2*x2, ..., then the product of
  // the powers whose bits are set in n. Below x = 2^(-100/n) the result is
  // under 2^-100, far below any tolerance, and returned as 0: the chain would
  // otherwise run through subnormals, which cost a microcode assist each on
  // x86 where flush-to-zero is off (lavapipe's compute threads measured 2x slower).
  static std::string chain(unsigned long n) {
    std::string body = fmt::format("    if (x < {}) {{\n        return 0.0;\n    }}\n",
                                   glsl_float(std::exp2(-100.0 / static_cast<double>(n))));
    std::vector<std::string> factors;
    std::string power = "x";
    for (unsigned long bit = 1; bit <= n; bit <<= 1) {
      if (bit > 1) {
        const std::string next = fmt::format("x{}", bit);
        body += fmt::format("    float {} = {} * {};\n", next, power, power);
        power = next;
      }
      if (n & bit) factors.push_back(power);
    }
    return body + fmt::format("    return {};", fmt::join(factors.rbegin(), factors.rend(), " * "));
  }

  data block() const {
    if (plan_.block.empty()) return data(false);
    data block;
    block.set("binding", std::to_string(probe_abi::kValuesBinding));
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

  data directional(const std::string& label, const std::string& to_light, bool baked,
                   const std::optional<Term>& diffuse, const std::optional<Term>& specular,
                   const std::string& light) const {
    data d;
    d.set("label", label);
    d.set("to_light", to_light);
    d.set("baked", baked);
    d.set("diffuse", optional_term(diffuse, light, "diffuse"));
    d.set("specular", optional_term(specular, light, "specular"));
    return d;
  }

  data point(const std::string& label, const std::string& position, const std::optional<Term>& diffuse,
             const std::optional<Term>& specular, const std::string& light) const {
    data d;
    d.set("label", label);
    d.set("position", position);
    d.set("diffuse", optional_term(diffuse, light, "diffuse"));
    d.set("specular", optional_term(specular, light, "specular"));
    return d;
  }

  static std::string runtime_direction(const std::string& light) {
    return "-phongc_normalize(" + light + ".direction.xyz)";
  }

  void set_lights(data& root) const {
    data directional_list{data::type::list};
    data point_list{data::type::list};
    for (const auto& l : plan_.directional)
      directional_list.push_back(directional(std::to_string(l.scene_index), glsl_vec3(l.to_light), true, l.diffuse,
                                             l.specular, {}));
    for (const auto& l : plan_.point)
      point_list.push_back(point(std::to_string(l.scene_index), glsl_vec3(l.position), l.diffuse, l.specular, {}));

    data directional_loop(false), point_loop(false);
    if (const auto& r = plan_.runtime_directional) {
      if (r->loop) {
        directional_loop = directional("", runtime_direction("values.directional[i]"), false, r->diffuse,
                                       r->specular, "values.directional[i]");
        directional_loop.set("bound", r->count_in_block ? "values.directional_count" : fmt::format("{}u", r->count));
      } else {
        for (std::size_t i = 0; i < r->count; ++i) {
          const std::string light = fmt::format("values.directional[{}]", i);
          directional_list.push_back(directional(std::to_string(i), runtime_direction(light), false, r->diffuse,
                                                 r->specular, light));
        }
      }
    }
    if (const auto& r = plan_.runtime_point) {
      if (r->loop) {
        point_loop = point("", "values.point[i].position.xyz", r->diffuse, r->specular, "values.point[i]");
        point_loop.set("bound", r->count_in_block ? "values.point_count" : fmt::format("{}u", r->count));
      } else {
        for (std::size_t i = 0; i < r->count; ++i) {
          const std::string light = fmt::format("values.point[{}]", i);
          point_list.push_back(point(std::to_string(i), light + ".position.xyz", r->diffuse, r->specular, light));
        }
      }
    }
    root.set("directional_lights", directional_list);
    root.set("point_lights", point_list);
    root.set("directional_loop", directional_loop);
    root.set("point_loop", point_loop);
  }

  const Plan& plan_;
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

Result<std::string> emit_glsl(const Plan& plan, ShaderStage stage) {
  mustache tmpl{std::string(stage == ShaderStage::Fragment ? templates::fragment : templates::probe)};
  // The values are GLSL made here, never scene text: nothing to escape.
  tmpl.set_custom_escape([](const std::string& text) { return text; });
  if (!tmpl.is_valid()) return internal_error("invalid template (a phongc bug): " + tmpl.error_message());
  std::string glsl = tmpl.render(Emitter(plan).root());
  if (!tmpl.is_valid()) return internal_error("template rendering failed (a phongc bug): " + tmpl.error_message());
  return tidy_blank_lines(glsl);
}

}  // namespace phongc
