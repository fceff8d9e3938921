#pragma once
// IEEE binary16 ("half", fp16) rounding, for a tier whose shaders compute in
// fp16: the values such a shader holds (values/held.h rounds the scene with
// it), so a reference computed from them does not count input rounding as
// shader error.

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

}  // namespace phongc
