#pragma once
#include "compare/compare.h"
#include "scene/scene.h"

namespace phongc {

// The tolerance of an fp32 shader against the double reference over the
// built-in spread; README "Tolerances" derives it.
Tolerance fp32_tolerance(const Scene& scene);

}  // namespace phongc
