#pragma once
// The oracle: the reference evaluator (reference/reference.h) at 113 bits,
// i.e. IEEE binary128's significand, to measure how far a shader or a
// lower-precision reference is from the model itself rather than from another
// rounded computation. Its error is some 1e-33 relative on ordinary inputs,
// far below any format's rounding, and it grows only where the model is
// ill-conditioned (max(R.V, 0)^alpha with a huge alpha, say), where it is
// still 2^60 times smaller than double's.
#include <array>
#include <vector>

#include <boost/multiprecision/cpp_bin_float.hpp>

#include "scene/scene.h"

namespace phongc::reference {

using OracleReal = boost::multiprecision::cpp_bin_float_quad;

// FragColor at 113 bits for the scene as given (call it with the scene rounded
// as the tier holds it, values/held.h held_by, and the
// samples as the shader received them, so input rounding is not counted as
// shader error), each channel then rounded to the nearest double (ties to
// even). Every double and float input converts to OracleReal exactly.
// Deterministic. Speed (one core of the development machine, Release): 10^5
// samples under three lights in about 0.7 s with an integer shininess and 1.4 s
// with a fractional one, whose pow (Boost's exp and log) costs some 11 us
// wherever R.V > 0; the double reference takes 8 ms.
std::vector<std::array<double, 3>> oracle_colors(const Scene& scene, const std::vector<Sample>& samples);

}  // namespace phongc::reference
