#include "emit/glsl_literal.h"

#include <charconv>

namespace phongc {
namespace {

template <class T>
std::string shortest(T value) {
  char buffer[40];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string text(buffer, end);
  // GLSL reads "1" as an int; to_chars gives no decimal point for integral
  // values, so one is added where there is no exponent ("1e+20" is a float).
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

}  // namespace

std::string glsl_literal(double value, LiteralType type) {
  switch (type) {
    case LiteralType::Half: return shortest(static_cast<float>(value)) + "HF";
    case LiteralType::Float: return shortest(static_cast<float>(value));
    case LiteralType::Double: return shortest(value) + "LF";
  }
  return shortest(static_cast<float>(value));
}

std::string glsl_vector(const std::array<double, 3>& value, LiteralType type) {
  const std::string x = glsl_literal(value[0], type), y = glsl_literal(value[1], type),
                    z = glsl_literal(value[2], type);
  const std::string name(vector_type(type));
  if (x == y && y == z) return name + "(" + x + ")";
  return name + "(" + x + ", " + y + ", " + z + ")";
}

std::string_view scalar_type(LiteralType type) {
  switch (type) {
    case LiteralType::Half: return "float16_t";
    case LiteralType::Float: return "float";
    case LiteralType::Double: return "double";
  }
  return "float";
}

std::string_view vector_type(LiteralType type) {
  switch (type) {
    case LiteralType::Half: return "f16vec3";
    case LiteralType::Float: return "vec3";
    case LiteralType::Double: return "dvec3";
  }
  return "vec3";
}

}  // namespace phongc
