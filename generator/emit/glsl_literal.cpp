#include "emit/glsl_literal.h"

#include <charconv>
#include <string_view>

namespace phongc {

std::string glsl_float(double value) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, static_cast<float>(value));
  std::string text(buffer, end);
  // GLSL reads "1" as an int and "1e+20" as a float; to_chars gives neither a
  // decimal point, so one is added only where there is no exponent.
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string glsl_vec3(const std::array<double, 3>& value) {
  const std::string x = glsl_float(value[0]), y = glsl_float(value[1]), z = glsl_float(value[2]);
  if (x == y && y == z) return "vec3(" + x + ")";
  return "vec3(" + x + ", " + y + ", " + z + ")";
}

}  // namespace phongc
