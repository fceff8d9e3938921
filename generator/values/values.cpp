#include "values/values.h"

#include <fmt/format.h>

#include <cfloat>
#include <cmath>
#include <cstring>

#include "analyse/plan.h"
#include "analyse/uniform_layout.h"

namespace phongc {
namespace {

void check_coefficient(const Scene& values, const Coefficient& built, const Coefficient& given, const char* key,
                       std::vector<Diagnostic>& errors) {
  const std::string pointer = std::string("/material/") + key;
  if (built.given != given.given)
    errors.push_back(values.located(make<diag::ValuesMaterialMismatch>(built.given ? "with" : "without", key),
                                    given.given ? pointer : "/material"));
  else if (built.rgb != given.rgb)
    errors.push_back(values.located(make<diag::ValuesKindMismatch>(built.rgb ? "an RGB" : "a scalar", key), pointer));
}

template <class Light>
void check_count(const Scene& values, const std::vector<Light>& built, const std::vector<Light>& given, const char* key,
                 std::vector<Diagnostic>& errors) {
  if (built.size() != given.size())
    errors.push_back(
        values.located(make<diag::ValuesCountMismatch>(built.size(), key, given.size()), std::string("/") + key));
}

class Packer {
 public:
  explicit Packer(std::uint32_t size) : bytes_(size) {}

  void vec4(std::uint32_t offset, const std::array<double, 3>& v, const char* what) {
    for (int c = 0; c < 3; ++c) put_float(offset + 4 * c, v[c], what);
  }
  void put_float(std::uint32_t offset, double x, const char* what) {
    if (!(std::abs(x) <= FLT_MAX)) {
      errors_.push_back(
          make<diag::ValuesDoNotFit>(fmt::format("{} value {:.9g} does not fit in a 32-bit float", what, x)));
      return;
    }
    const float f = static_cast<float>(x);
    std::memcpy(bytes_.data() + offset, &f, 4);
  }
  void put_uint(std::uint32_t offset, std::uint32_t x) { std::memcpy(bytes_.data() + offset, &x, 4); }

  std::vector<std::byte> bytes_;
  std::vector<Diagnostic> errors_;
};

template <class Light>
void pack_lights(Packer& p, const UniformMember& array, const std::vector<Light>& lights, const char* what) {
  if (lights.size() > array.array_count) {
    p.errors_.push_back(
        make<diag::ValuesDoNotFit>(fmt::format("{} {} exceed the block's {}", lights.size(), what, array.array_count)));
    return;
  }
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const std::uint32_t base = array.offset + static_cast<std::uint32_t>(i) * array.array_stride;
    for (const auto& field : array.fields) {
      const std::uint32_t at = base + field.offset;
      if constexpr (std::is_same_v<Light, DirectionalLight>) {
        if (field.value == UniformValue::LightDirection) p.vec4(at, lights[i].direction, what);
      } else {
        if (field.value == UniformValue::LightPosition) p.vec4(at, lights[i].position, what);
      }
      if (field.value == UniformValue::LightDiffuse) p.vec4(at, lights[i].diffuse, what);
      if (field.value == UniformValue::LightSpecular) p.vec4(at, lights[i].specular, what);
    }
  }
}

}  // namespace

Result<Scene> apply_values(const Scene& structure, const Scene& values) {
  std::vector<Diagnostic> errors;
  Scene effective = structure;
  effective.runtime.values_given = true;
  if (structure.runtime.scene) {
    const Material &built = structure.material, &given = values.material;
    check_coefficient(values, built.ambient, given.ambient, "ambient", errors);
    check_coefficient(values, built.diffuse, given.diffuse, "diffuse", errors);
    check_coefficient(values, built.specular, given.specular, "specular", errors);
    if (built.textured() != given.textured())
      errors.push_back(
          values.located(make<diag::ValuesTextureMismatch>(built.textured() ? "with" : "without"), "/material/color"));
    effective.ambient = values.ambient;
    effective.camera = values.camera;
    effective.material = values.material;
  }
  if (structure.runtime.scene || structure.runtime.directional) {
    check_count(values, structure.directional_lights, values.directional_lights, "directional_lights", errors);
    effective.directional_lights = values.directional_lights;
  }
  if (structure.runtime.scene || structure.runtime.point) {
    check_count(values, structure.point_lights, values.point_lights, "point_lights", errors);
    effective.point_lights = values.point_lights;
  }
  if (!structure.runtime.any()) errors.push_back(values.located(make<diag::ValuesForBakedShader>(), ""));
  if (!errors.empty()) return errors;
  return effective;
}

Result<std::vector<std::byte>> pack_values(const UniformBlock& block, const Scene& scene) {
  if (!scene.runtime.values_given) return scene.located(make<diag::ValuesNeeded>(), "");
  Packer p(block.size);
  const Material& m = scene.material;
  for (const auto& member : block.members) {
    switch (member.value) {
      case UniformValue::DirectionalCount:
        p.put_uint(member.offset, static_cast<std::uint32_t>(scene.directional_lights.size()));
        break;
      case UniformValue::PointCount:
        p.put_uint(member.offset, static_cast<std::uint32_t>(scene.point_lights.size()));
        break;
      case UniformValue::Shininess: p.put_float(member.offset, m.shininess, "shininess"); break;
      case UniformValue::Flags: p.put_uint(member.offset, uber_flags(m)); break;
      case UniformValue::Ambient: p.vec4(member.offset, total_ambient(scene), "ambient"); break;
      case UniformValue::Camera: p.vec4(member.offset, scene.camera, "camera"); break;
      case UniformValue::MaterialAmbient: p.vec4(member.offset, m.ambient.value, "material ambient"); break;
      case UniformValue::MaterialDiffuse: p.vec4(member.offset, m.diffuse.value, "material diffuse"); break;
      case UniformValue::MaterialSpecular: p.vec4(member.offset, m.specular.value, "material specular"); break;
      case UniformValue::MaterialColor:
        p.vec4(member.offset, m.textured() ? Rgb{1, 1, 1} : std::get<Rgb>(m.color), "colour");
        break;
      case UniformValue::DirectionalLights:
        pack_lights(p, member, scene.directional_lights, "directional lights");
        break;
      case UniformValue::PointLights: pack_lights(p, member, scene.point_lights, "point lights"); break;
      default: break;  // Fields are packed with their array.
    }
  }
  if (!p.errors_.empty()) return p.errors_;
  return std::move(p.bytes_);
}

}  // namespace phongc
