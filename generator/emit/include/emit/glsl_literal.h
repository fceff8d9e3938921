#pragma once
// GLSL literals for baked constants: locale-free, and the shortest text that
// reads back as exactly the same value (std::to_chars), so generated code is
// byte-identical on every machine and loses nothing beyond the rounding to
// the literal's type.
#include <array>
#include <string>
#include <string_view>

namespace phongc {

// The GLSL scalar type a literal is written for.
enum class LiteralType {
  Half,    // float16_t: the float's shortest text and the "HF" suffix; the compiler rounds it to half.
  Float,   // float: no suffix.
  Double,  // double: the double's shortest text and the "LF" suffix.
};

// e.g. Float: 0.1 -> "0.1", 1 -> "1.0", 1e20 -> "1e+20"; Double: 0.1 -> "0.1LF".
// A Float or Half `value` must fit in a float (the analysis guarantees it).
std::string glsl_literal(double value, LiteralType type);

// "vec3(x, y, z)" (f16vec3, dvec3), or "vec3(x)" when all three literals are the same.
std::string glsl_vector(const std::array<double, 3>& value, LiteralType type);

// The fp32 forms, the common case.
inline std::string glsl_float(double value) { return glsl_literal(value, LiteralType::Float); }
inline std::string glsl_vec3(const std::array<double, 3>& value) { return glsl_vector(value, LiteralType::Float); }

// "float16_t", "float", "double"; "f16vec3", "vec3", "dvec3".
std::string_view scalar_type(LiteralType type);
std::string_view vector_type(LiteralType type);

}  // namespace phongc
