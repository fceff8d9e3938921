#pragma once
// The run-time values block as an application sees it: a C++ header with the
// matching struct (static_asserts on every offset and on the size), written
// from the plan's one layout (the reflection JSON, emit/reflection.h, too).
#include <string>

#include "analyse/plan.h"

namespace phongc {

// C++17; the struct is PhongcValues in namespace phongc_<scene name>.
std::string emit_values_header(const Plan& plan);

}  // namespace phongc
