#pragma once
// Stage 2, analyse: Scene -> Plan. The plan says which terms the shader
// computes and with which constants; the emitter follows it and decides
// nothing about the scene itself.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "scene/scene.h"

namespace phongc {

// Where FragColor's factor C comes from.
enum class ColorSource {
  Unused,    // Some material constant is RGB: FragColor = I.
  Folded,    // A constant colour, multiplied into every constant below.
  Texture,   // Sampled; the shader multiplies I by the texel.
};

// How max(R.V, 0)^alpha is computed.
enum class SpecularPower {
  One,  // alpha = 0: the factor is 1 everywhere (0^0 = 1), so R and V are not needed.
  Pow,  // The builtin pow.
};

// One light as the shader computes it. Intensity products are folded in
// double: m_d * l_d (* C), m_s * l_s (* C). An absent term is not computed.
struct DirectionalTerm {
  std::size_t scene_index = 0;
  Vec3 to_light{0, 0, 1};  // S = -normalize(direction), in double.
  std::optional<Rgb> diffuse;
  std::optional<Rgb> specular;
};

struct PointTerm {
  std::size_t scene_index = 0;
  Vec3 position{0, 0, 0};
  std::optional<Rgb> diffuse;
  std::optional<Rgb> specular;
};

// One decision and why, in words a user reads (`phongc explain`).
struct Decision {
  std::string subject;  // "specular", "directional light 0", ...
  std::string action;   // "dropped", "folded", ...
  std::string reason;
};

struct Plan {
  std::string scene_name;
  ColorSource color_source = ColorSource::Unused;
  std::uint32_t texture_binding = 0;
  std::optional<Rgb> ambient;  // m_a * a (* C); absent when zero.
  Vec3 camera{0, 0, 0};
  SpecularPower specular_power = SpecularPower::One;
  double shininess = 0;
  std::vector<DirectionalTerm> directional;
  std::vector<PointTerm> point;
  std::vector<Decision> decisions;

  bool needs_view() const;  // Some specular term needs V (alpha != 0).
};

// Fails when a constant the fp32 shader needs is not representable, or when
// the lighting could overflow fp32, with the pointer of the value at fault.
Result<Plan> analyse(const Scene& scene);

}  // namespace phongc
