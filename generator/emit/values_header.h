#pragma once
// The run-time values block as an application sees it: a C++ header with the
// matching struct (static_asserts on every offset and on the size) and a
// reflection JSON. Both are written from the plan's one layout.
#include <string>

#include "analyse/plan.h"

namespace phongc {

// C++17; the struct is PhongcValues in namespace phongc_<scene name>.
std::string emit_values_header(const Plan& plan);

// {"block": "PhongcValues", "set", "binding", "size", "members": [{"name",
// "type", "offset", "size", "array_count", "array_stride", "members"}]};
// {"block": null} when the shader reads no run-time values.
std::string emit_values_reflection(const Plan& plan);

}  // namespace phongc
