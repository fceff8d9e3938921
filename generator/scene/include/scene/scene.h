#pragma once
// The typed scene: what the loader produces and every later stage reads.
// Values are kept as the doubles the JSON gave; each stage decides how to
// round them for its own precision.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "common/diagnostic.h"
#include "common/json_pointer.h"
#include "common/precision.h"

namespace phongc {

using Vec3 = std::array<double, 3>;
using Rgb = std::array<double, 3>;

// A material constant: one number for every channel, or one per channel.
// A scalar is stored with all three channels equal, so arithmetic never needs
// to ask which it is; `rgb` only records what the scene said.
struct Coefficient {
  Rgb value{0, 0, 0};
  bool rgb = false;
  bool given = false;  // The scene has the key: with run-time values, the term exists even at 0.
};

struct TextureColor {
  std::uint32_t binding = 0;  // Descriptor binding of the sampler2D in set 0.
};

struct Material {
  Coefficient ambient;
  Coefficient diffuse;
  Coefficient specular;
  double shininess = 0;
  std::variant<Rgb, TextureColor> color = Rgb{1, 1, 1};

  bool any_rgb() const { return ambient.rgb || diffuse.rgb || specular.rgb; }
  bool textured() const { return std::holds_alternative<TextureColor>(color); }
};

struct DirectionalLight {
  Vec3 direction{0, 0, -1};  // Direction the light travels; never zero.
  Rgb ambient{0, 0, 0};
  Rgb diffuse{0, 0, 0};
  Rgb specular{0, 0, 0};
};

struct PointLight {
  Vec3 position{0, 0, 0};
  Rgb ambient{0, 0, 0};
  Rgb diffuse{0, 0, 0};
  Rgb specular{0, 0, 0};
};

// Which values the shaders read from a uniform block at run time instead of
// baking them. The structure (counts, scalar or RGB, which terms exist) is
// specialised either way.
struct RuntimeValues {
  bool scene = false;        // "runtime": true: every value.
  bool directional = false;  // "directional_lights": {"count": N} or {"values": [...]}.
  bool point = false;        // "point_lights": likewise.
  bool values_given = true;  // False when a list gave only its count: a run needs values from elsewhere.

  bool any() const { return scene || directional || point; }
};

struct Scene {
  std::string name;  // Used for file names and reports, never pasted into GLSL.
  std::string file;  // The file it was loaded from, for diagnostics of later stages.
  // Where each value stood in that file, by JSON pointer, so a later stage
  // that refuses a value (it does not fit fp32, say) can say where it is.
  std::map<std::string, SourceLocation> locations;
  Rgb ambient{0, 0, 0};
  Vec3 camera{0, 0, 0};
  Material material;
  std::vector<DirectionalLight> directional_lights;
  std::vector<PointLight> point_lights;
  RuntimeValues runtime;
  std::optional<Precision> precision;  // "precision"; the command line's --precision overrides it.
  // "precision": "auto" with "tolerance": the cheapest tier and variant whose
  // error bound meets it is chosen (pipeline/choose.h).
  struct AccuracyGoal {
    enum class Measure { Lsb8, Relative } measure = Measure::Lsb8;
    double value = 0.5;
  };
  std::optional<AccuracyGoal> accuracy_goal;

  // `d` placed at the value `pointer` names in this scene's file: the one
  // lookup every later stage uses, so no diagnostic with a pointer lacks its
  // line and column. A pointer the file does not have (a key left out, a
  // value given on the command line) gets the nearest enclosing value's place.
  Diagnostic located(Diagnostic d, std::string pointer) const {
    if (const SourceLocation* place = nearest_place(locations, pointer)) d.location = *place;
    d.file = file;
    d.pointer = std::move(pointer);
    return d;
  }
};

// One shading sample: a surface point as the shader receives it. Stored in
// float because that is what the probe uploads; references evaluate at these
// exact values so input rounding is never counted as shader error.
struct Sample {
  std::array<float, 3> position{0, 0, 0};
  std::array<float, 3> normal{0, 0, 1};
  std::array<float, 3> color{1, 1, 1};  // Stands for the texel when the colour is a texture.

  bool operator==(const Sample&) const = default;
};

struct SampleSet {
  std::optional<Vec3> camera;  // Overrides the scene's camera when present.
  std::vector<Sample> samples;
};

}  // namespace phongc
