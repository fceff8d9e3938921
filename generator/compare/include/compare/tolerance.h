#pragma once
#include "common/precision.h"
#include "compare/compare.h"
#include "scene/scene.h"

namespace phongc {

// The tolerance of a shader of `precision` against the high-precision
// reference over the built-in spread; docs/accuracy.md derives it.
Tolerance tolerance_for(const Scene& scene, Precision precision);

inline Tolerance fp32_tolerance(const Scene& scene) { return tolerance_for(scene, Precision::Fp32); }

}  // namespace phongc
