#pragma once
// Stage beside emit: Plan -> an error bound for each sample, propagated from
// the Vulkan specification's precision of every operation the emitted shader
// performs (add and multiply correctly rounded, division 2.5 ULP, inversesqrt
// 2 ULP, exp2 (3 + 2|x|) ULP, log2 3 ULP outside [0.5, 2] and 2^-21 absolute
// inside, pow as exp2(y log2 x); the fp16 figures where they differ), the way
// the Vulkan CTS builds an acceptance interval for each input.
#include <array>
#include <vector>

#include "analyse/plan.h"
#include "scene/scene.h"

namespace phongc {

// |shader - exact| for each sample and channel is at most this, where
// `scene` holds the values the shader computes with (compare/tolerance.h
// as_held_by, or the effective scene of run-time values) and the exact
// answer is the model evaluated at those values. First order in the errors,
// with the second-order term of each product kept. A bound of +inf says the
// form cannot promise anything there (a plain normalisation whose dot(v, v)
// overflows, say).
std::vector<std::array<double, 3>> error_bounds(const Plan& plan, const Scene& scene,
                                                const std::vector<Sample>& samples);

}  // namespace phongc
