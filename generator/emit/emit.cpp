#include "emit/emit.h"

#include <fmt/format.h>

#include <cmath>

#include <kainjow/mustache.hpp>

#include "common/probe_abi.h"
#include "common/shader_interface.h"
#include "emit/interface.h"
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
  Emitter(const Plan& plan, ShaderStage stage, FragmentVariant variant)
      : plan_(plan),
        stage_(stage),
        variant_(variant),
        geometry_(plan.precision == Precision::Fp16   ? LiteralType::Half
                  : plan.precision == Precision::Fp64 ? LiteralType::Double
                                                      : LiteralType::Float),
        position_(plan.precision == Precision::Fp64 ? LiteralType::Double : LiteralType::Float),
        sums_(position_) {}

  data root() const {
    data root;
    root.set("takes_texel", plan_.takes_texel());
    set_interface(root);
    root.set("fp16", plan_.precision == Precision::Fp16);
    const auto form = plan_.specular_power;
    const bool fp64 = plan_.precision == Precision::Fp64;
    root.set("fp64_pow", fp64 && (form == SpecularPower::Pow || form == SpecularPower::Uniform ||
                                  form == SpecularPower::Stable));
    root.set("stable_power", form == SpecularPower::Stable);
    // fp64's own log is accurate near 1, so only fp16 and fp32 take the series.
    root.set("log1p_series", !fp64);
    root.set("sixteenth", glsl_literal(0.0625, geometry_));
    for (int k = 2; k <= 8; ++k)
      root.set(fmt::format("c{}", k), glsl_literal((k % 2 == 0 ? -1.0 : 1.0) / k, geometry_));
    root.set("log", fp64 ? "phongc_log64" : "log");
    root.set("r1", glsl_literal(1, geometry_));
    root.set("plain_normalize", plan_.normalizes_plainly());
    root.set("lengths_in_range", plan_.plain_lengths_in_range);
    const SquaredLengthRange plain_range = plain_normalize_range(plan_.precision);
    root.set("safe_low", glsl_literal(plain_range.low, position_));
    root.set("safe_high", glsl_literal(plain_range.high, position_));
    // A point light's r^2 = dot(d, d) once: the plain form normalises d from it too.
    root.set("direction_of_d", plan_.normalizes_plainly() ? "phongc_direction(d, r2)" : "phongc_normalize(d)");
    root.set("stable_attenuation", plan_.stable_attenuation);
    const bool compensated = plan_.sum == SumForm::Compensated;
    root.set("compensated", compensated);
    root.set("add_open", compensated ? "phongc_add(I, Ic, " : "I += ");
    root.set("add_close", compensated ? ")" : "");
    // Types: geometry (directions, dot products, the specular power),
    // positions (and distances), and sums (I and the constants).
    root.set("real", std::string(scalar_type(geometry_)));
    root.set("vec", std::string(vector_type(geometry_)));
    root.set("pos", std::string(scalar_type(position_)));
    root.set("pvec", std::string(vector_type(position_)));
    root.set("r0", glsl_literal(0, geometry_));
    root.set("r2", glsl_literal(2, geometry_));
    root.set("p0", glsl_literal(0, position_));
    root.set("p1", glsl_literal(1, position_));
    root.set("scalar", plan_.scalar);
    root.set("type", std::string(plan_.scalar ? scalar_type(sums_) : vector_type(sums_)));
    root.set("out", std::string(vector_type(sums_)));
    root.set("out4", sums_ == LiteralType::Double ? "dvec4" : "vec4");
    root.set("zero", plan_.scalar ? glsl_literal(0, sums_) : glsl_vector({0, 0, 0}, sums_));
    root.set("ambient", plan_.ambient ? term(*plan_.ambient, "values", "ambient") : glsl_literal(0, sums_));
    if (!plan_.scalar && !plan_.ambient) root.set("ambient", glsl_vector({0, 0, 0}, sums_));
    root.set("needs_view", plan_.needs_view());
    root.set("camera", plan_.camera_in_block ? "values.camera.xyz" : glsl_vector(plan_.camera, position_));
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
    root.set("samples_block", std::string(probe_abi::kSamplesBlockName));
    root.set("colors_block", std::string(probe_abi::kColorsBlockName));
    root.set("push_constants_block", std::string(probe_abi::kPushConstantsName));
    root.set("lighting", partial(templates::lighting));
    root.set("directional_light", partial(templates::directional_light));
    root.set("point_light", partial(templates::point_light));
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

  std::string constant(const Rgb& value) const {
    return plan_.scalar ? glsl_literal(value[0], sums_) : glsl_vector(value, sums_);
  }

  // The term's baked constant times its run-time factors; `light` names the
  // block member holding the light's intensity (`field` of it).
  std::string term(const Term& t, const std::string& light, const std::string& field) const {
    std::vector<std::string> factors;
    const bool unit = t.constant == Rgb{1, 1, 1};
    if (!unit || (!t.times_material && !t.times_light)) factors.push_back(constant(t.constant));
    // The block holds fp32; fp64 widens each value before multiplying, so no
    // product is rounded to fp32.
    const bool widen = sums_ == LiteralType::Double;
    auto from_block = [&](const std::string& member) { return widen ? "dvec3(" + member + ")" : member; };
    if (t.times_material) factors.push_back(from_block("values.material_" + field + ".rgb"));
    if (t.times_light) factors.push_back(from_block(light + "." + field + ".rgb"));
    return fmt::format("{}", fmt::join(factors, " * "));
  }

  data optional_term(const std::optional<Term>& t, const std::string& light, const std::string& field) const {
    if (!t) return data(false);
    data section;
    section.set("value", term(*t, light, field));
    return section;
  }

  // The specular power's statements, after `x = max(dot(R, V), 0)`.
  std::string power() const {
    const bool fp64 = plan_.precision == Precision::Fp64;
    switch (plan_.specular_power) {
      case SpecularPower::One: return {};
      case SpecularPower::Linear: return "    return x;";
      case SpecularPower::Pow:
        return fp64 ? fmt::format("    return phongc_pow64(x, {});", glsl_literal(plan_.shininess, geometry_))
                    : fmt::format("    return pow(x, {});", glsl_literal(plan_.shininess, geometry_));
      case SpecularPower::Uniform:
        // pow(0, 0) is undefined in Vulkan (lavapipe returns 0); the model says 1.
        return fmt::format("    return values.shininess == 0.0 ? {} : {}(x, {}(values.shininess));",
                           glsl_literal(1, geometry_), fp64 ? "phongc_pow64" : "pow", scalar_type(geometry_));
      case SpecularPower::Chain: return chain(static_cast<unsigned long>(plan_.shininess));
      case SpecularPower::Stable:
        // 1 - R.V = |R - V|^2 / 2 for unit R and V: exact where R.V is near 1,
        // where 1 - x itself would cancel. x = 0 also covers a zero R (the
        // light on the point) or V (the camera on it), where h would lie.
        return fmt::format("    {} D = R - V;\n    {} h = {} * dot(D, D);\n"
                           "    if (x == {} || h >= {}) {{\n        return {};\n    }}\n"
                           "    return {}({} * phongc_log1p(-h));",
                           vector_type(geometry_), scalar_type(geometry_), glsl_literal(0.5, geometry_),
                           glsl_literal(0, geometry_), glsl_literal(1, geometry_), glsl_literal(0, geometry_),
                           fp64 ? "phongc_exp64" : "exp", glsl_literal(plan_.shininess, geometry_));
    }
    return {};
  }

  // x^n by repeated squaring: x2 = x*x, x4 = x2*x2, ..., then the product of
  // the powers whose bits are set in n. Below x = 2^(-E/n) the result is
  // under 2^-E, far below the tier's resolution, and returned as 0: the chain
  // would otherwise run through subnormals, which cost a microcode assist each
  // on x86 where flush-to-zero is off (lavapipe's compute threads: measured 2x
  // slower). E is chain_cutoff_exponent (analyse/plan.h).
  std::string chain(unsigned long n) const {
    const double e = chain_cutoff_exponent(plan_.precision);
    const std::string real(scalar_type(geometry_));
    std::string body = fmt::format("    if (x < {}) {{\n        return {};\n    }}\n",
                                   glsl_literal(std::exp2(-e / static_cast<double>(n)), geometry_),
                                   glsl_literal(0, geometry_));
    std::vector<std::string> factors;
    std::string power = "x";
    for (unsigned long bit = 1; bit <= n; bit <<= 1) {
      if (bit > 1) {
        const std::string next = fmt::format("x{}", bit);
        body += fmt::format("    {} {} = {} * {};\n", real, next, power, power);
        power = next;
      }
      if (n & bit) factors.push_back(power);
    }
    return body + fmt::format("    return {};", fmt::join(factors.rbegin(), factors.rend(), " * "));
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
      directional_list.push_back(directional(std::to_string(l.scene_index), glsl_vector(l.to_light, geometry_), true,
                                             l.diffuse, l.specular, {}));
    for (const auto& l : plan_.point)
      point_list.push_back(
          point(std::to_string(l.scene_index), glsl_vector(l.position, position_), l.diffuse, l.specular, {}));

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
  const ShaderStage stage_;
  const FragmentVariant variant_;
  const LiteralType geometry_;  // Directions, dot products, the specular power.
  const LiteralType position_;  // Positions and distances.
  const LiteralType sums_;      // I and the constants it sums: fp32 even for fp16.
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

Result<std::string> emit_glsl(const Plan& plan, ShaderStage stage, FragmentVariant variant) {
  if (variant == FragmentVariant::Capture && stage != ShaderStage::Fragment)
    return make<diag::Misuse>(fmt::format("the capture variant is a fragment shader's, not a {} shader's",
                                          stage_name(stage)));
  const std::string_view text = stage == ShaderStage::Fragment ? templates::fragment
                                : stage == ShaderStage::Vertex ? templates::vertex
                                                               : templates::probe;
  mustache tmpl{std::string(text)};
  // The values are GLSL made here, never scene text: nothing to escape.
  tmpl.set_custom_escape([](const std::string& text) { return text; });
  if (!tmpl.is_valid()) return make<diag::TemplateFailed>("invalid template", tmpl.error_message());
  std::string glsl = tmpl.render(Emitter(plan, stage, variant).root());
  if (!tmpl.is_valid()) return make<diag::TemplateFailed>("template rendering failed", tmpl.error_message());
  return tidy_blank_lines(glsl);
}

}  // namespace phongc
