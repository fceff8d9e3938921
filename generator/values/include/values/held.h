#pragma once
// The scene as a shader holds it: what the oracle and the bound evaluate at,
// so that a check does not count the rounding of the shader's inputs as its
// error (a light "on" a sample stays exactly on it). Every rounding of the
// scene a tier holds lives here, each from the formats common/float_format.h
// gives the tier: its constants, positions and sums in
// constants_format_of(precision), the specular power's exponent in the
// geometry's, format_of(precision); a run-time block's values in binary32.
#include "analyse/plan.h"
#include "common/float_format.h"
#include "common/precision.h"
#include "scene/scene.h"

namespace phongc {

// x rounded to the nearest number of `format` (binary16, binary32 or
// binary64) and back to double, once, ties to even; beyond the format's range
// an infinity, as IEEE overflow gives.
double rounded_into(double x, const FloatFormat& format);

// Every number of `scene` (ambient, camera, material coefficients and
// shininess, constant colour, light directions, positions and colours)
// rounded into `format`. Nothing is refused: a value beyond the format's range
// becomes inf, a shininess too, and the reference computed from such a scene
// may be inf or NaN where the model's is not, exactly as a shader holding that
// value would be; measure_errors (compare/metrics.h) counts those samples as
// non-finite. A light direction that rounds to zero stays zero; the reference
// normalises it to zero, i.e. the light then contributes only its ambient.
// Names, file, locations and the run-time settings are copied unchanged.
Scene rounded_into(const Scene& scene, const FloatFormat& format);

// As a baked shader of `precision` holds the scene.
Scene held_by(const Scene& scene, Precision precision);

// As a shader of `plan` holds it: baked values as its precision holds them,
// run-time values as the binary32 block holds them (its `ambient` the sum a,
// rounded once).
Scene held_by(const Scene& scene, const Plan& plan);

}  // namespace phongc
