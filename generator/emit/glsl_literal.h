#pragma once
// GLSL literals for baked constants: locale-free, and the shortest text that
// reads back as exactly the same float (std::to_chars), so generated code is
// byte-identical on every machine and loses nothing beyond the fp32 rounding.
#include <string>

#include "scene/scene.h"

namespace phongc {

// The float nearest to `value`, e.g. 0.1 -> "0.1", 1 -> "1.0", 1e20 -> "1e+20".
// `value` must fit in a float (the analysis stage guarantees it).
std::string glsl_float(double value);

// "vec3(x, y, z)", or "vec3(x)" when all three literals are the same.
std::string glsl_vec3(const std::array<double, 3>& value);

}  // namespace phongc
