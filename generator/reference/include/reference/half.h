#pragma once
// IEEE binary16 ("half", fp16) rounding, for a tier whose shaders compute in
// fp16: the values such a shader holds, so a reference computed from them does
// not count input rounding as shader error. The fp32 counterpart is
// rounded_to_float in compare/spread.h.
#include "scene/scene.h"

namespace phongc {

// x rounded to the nearest binary16 number and back to double, in one rounding
// straight from double (never through float, which could round twice), ties to
// even, independent of the floating-point environment's rounding mode:
//  - binary16 has 11 significant bits, normals from 2^-14 up to 65504, and
//    subnormals spaced 2^-24 below 2^-14;
//  - |x| >= 65520 (halfway between 65504 and the next power of two, 65536,
//    which a tie rounds to) becomes +-inf, as IEEE overflow does; +-inf stays;
//  - |x| <= 2^-25 (half the smallest subnormal, a tie going to the even 0)
//    becomes a zero of x's sign; the sign of zero is kept; NaN stays NaN.
double round_to_half(double x);

// The scene with every number (ambient, camera, material coefficients and
// shininess, constant colour, light directions, positions and colours)
// rounded by round_to_half. Nothing is refused: a value beyond 65504 becomes
// inf, a shininess too, and the reference computed from such a scene may be
// inf or NaN where the model's is not, exactly as an fp16 shader holding that
// value would be; measure_errors (compare/metrics.h) counts those samples as
// non-finite. A light direction that rounds to zero (every component below
// 2^-25) stays zero; the reference normalises it to zero, i.e. the light then
// contributes only its ambient. Names, file, locations and the run-time
// settings are copied unchanged.
Scene rounded_to_half(const Scene& scene);

}  // namespace phongc
