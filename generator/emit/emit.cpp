#include "emit/emit.h"

#include <kainjow/mustache.hpp>

#include "common/probe_abi.h"
#include "emit/glsl_literal.h"
#include "emit/templates.h"

namespace phongc {
namespace {

using kainjow::mustache::data;
using kainjow::mustache::mustache;

// An optional intensity as a section: present -> {value: "vec3(...)"}.
data optional_term(const std::optional<Rgb>& term) {
  if (!term) return data(false);
  data section;
  section.set("value", glsl_vec3(*term));
  return section;
}

template <class Term>
data light_section(const Term& term, const char* vector_name, const Vec3& vector) {
  data light;
  light.set("scene_index", std::to_string(term.scene_index));
  light.set(vector_name, glsl_vec3(vector));
  light.set("diffuse", optional_term(term.diffuse));
  light.set("specular", optional_term(term.specular));
  return light;
}

data lighting_data(const Plan& plan) {
  data root;
  root.set("textured", plan.color_source == ColorSource::Texture);
  root.set("texture_binding", std::to_string(plan.texture_binding));
  root.set("ambient", glsl_vec3(plan.ambient.value_or(Rgb{0, 0, 0})));
  root.set("needs_view", plan.needs_view());
  root.set("camera", glsl_vec3(plan.camera));
  root.set("pow", plan.specular_power == SpecularPower::Pow);
  root.set("shininess", glsl_float(plan.shininess));

  data directional{data::type::list};
  for (const auto& term : plan.directional) directional.push_back(light_section(term, "to_light", term.to_light));
  root.set("directional_lights", directional);

  data point{data::type::list};
  for (const auto& term : plan.point) point.push_back(light_section(term, "position", term.position));
  root.set("point_lights", point);

  root.set("workgroup_size", std::to_string(probe_abi::kWorkgroupSize));
  root.set("samples_binding", std::to_string(probe_abi::kSamplesBinding));
  root.set("colors_binding", std::to_string(probe_abi::kColorsBinding));
  root.set("lighting", kainjow::mustache::partial([] { return std::string(templates::lighting); }));
  return root;
}

}  // namespace

Result<std::string> emit_glsl(const Plan& plan, ShaderStage stage) {
  mustache tmpl{std::string(stage == ShaderStage::Fragment ? templates::fragment : templates::probe)};
  // The values are GLSL literals made here, never scene text: nothing to escape.
  tmpl.set_custom_escape([](const std::string& text) { return text; });
  if (!tmpl.is_valid()) return internal_error("invalid template (a phongc bug): " + tmpl.error_message());
  std::string glsl = tmpl.render(lighting_data(plan));
  if (!tmpl.is_valid()) return internal_error("template rendering failed (a phongc bug): " + tmpl.error_message());
  return glsl;
}

}  // namespace phongc
