#pragma once
// The uniform block of run-time values, laid out by std140's rules. One
// description serves the GLSL declaration, the C++ header, the reflection
// JSON and the code that fills the block, so they cannot disagree.
#include <cstdint>
#include <string>
#include <vector>

namespace phongc {

// What a member holds; the filler looks values up by this, never by name.
enum class UniformValue {
  DirectionalCount,  // uint: lights in use (uber-shader).
  PointCount,        // uint
  Shininess,         // float: alpha.
  Flags,             // uint: kFlag* bits (uber-shader).
  Ambient,           // vec4: a, the scene's ambient plus every light's ambient.
  Camera,            // vec4: xyz.
  MaterialAmbient,   // vec4: m_a (a scalar in all three channels).
  MaterialDiffuse,
  MaterialSpecular,
  MaterialColor,      // vec4: C.
  DirectionalLights,  // array of PhongcDirectionalLight.
  PointLights,        // array of PhongcPointLight.
  LightDirection,     // vec4 field: the direction the light travels.
  LightPosition,      // vec4 field.
  LightDiffuse,       // vec4 field: l_d.
  LightSpecular,      // vec4 field: l_s.
};

// Flags bits, for the uber-shader.
inline constexpr std::uint32_t kFlagMultiplyByColor = 1;  // FragColor = I * C, C from MaterialColor.
inline constexpr std::uint32_t kFlagMultiplyByTexel = 2;  // FragColor = I * texel.
inline constexpr std::uint32_t kFlagSpecular = 4;         // m_s is not 0: compute the specular terms.

struct UniformMember {
  UniformValue value = UniformValue::Ambient;
  std::string name;  // GLSL and C++ member name.
  std::string type;  // "uint", "float", "vec4", or the struct's name.
  std::uint32_t offset = 0;
  std::uint32_t size = 0;         // Of one element.
  std::uint32_t array_count = 0;  // 0: not an array.
  std::uint32_t array_stride = 0;
  std::vector<UniformMember> fields;  // Of the struct, offsets relative to it.
};

struct UniformBlock {
  std::vector<UniformMember> members;
  std::uint32_t size = 0;  // Rounded up to 16, as std140 pads a block.

  bool empty() const { return members.empty(); }
};

// Appends members in order and gives each its std140 offset: 4-byte scalars
// on 4, vec4 on 16, arrays of structs on 16 with a stride rounded up to 16.
class UniformLayoutBuilder {
 public:
  void scalar(UniformValue value, std::string name, std::string type);
  void vec4(UniformValue value, std::string name);
  // `fields` are vec4 members: (value, name) pairs.
  void struct_array(UniformValue value, std::string name, std::string type, std::uint32_t count,
                    const std::vector<std::pair<UniformValue, std::string>>& fields);
  UniformBlock finish() const;

 private:
  std::uint32_t place(std::uint32_t alignment, std::uint32_t bytes);
  UniformBlock block_;
  std::uint32_t end_ = 0;
};

}  // namespace phongc
