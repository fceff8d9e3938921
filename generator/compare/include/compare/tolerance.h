#pragma once
#include "common/precision.h"
#include "compare/compare.h"
#include "scene/scene.h"

namespace phongc {

// The tolerance of a shader of `precision` against the high-precision
// reference over the built-in spread; README "Tolerances" derives it.
Tolerance tolerance_for(const Scene& scene, Precision precision);

inline Tolerance fp32_tolerance(const Scene& scene) { return tolerance_for(scene, Precision::Fp32); }

// The scene as a shader of `precision` holds it, for the reference to be
// evaluated at: fp16 and fp32 keep constants in fp32 (fp16 rounds the
// shininess to half too), fp64 keeps the scene's doubles.
Scene as_held_by(const Scene& scene, Precision precision);

}  // namespace phongc
