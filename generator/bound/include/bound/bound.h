#pragma once
// Stage beside emit: Plan -> an error bound for each sample, by walking the
// operation graph the emitter prints (graph/lower.h) with the Vulkan
// specification's precision of each operation (add and multiply correctly
// rounded, division 2.5 ULP, inversesqrt 2 ULP, exp2 (3 + 2|x|) ULP, log2
// 3 ULP outside [0.5, 2] and 2^-21 absolute inside, pow as exp2(y log2 x);
// the fp16 figures where they differ) and of the library functions, the way
// the Vulkan CTS builds an acceptance interval for each input: each value an
// interval of what the shader may hold, beside the model's exact value.
// Each call compiles the walk for its program and scene once, into numbered
// slots with the scene's values computed, then runs it per sample
// (walk.h beside the sources).
#include <array>
#include <vector>

#include "analyse/plan.h"
#include "graph/graph.h"
#include "scene/scene.h"

namespace phongc {

// |shader - exact| for each sample and channel is at most this, where
// `scene` holds the values the shader computes with (values/held.h held_by)
// and the exact
// answer is the model evaluated at those values. A bound of +inf says the
// form cannot promise anything there (a plain normalisation whose dot(v, v)
// overflows, say).
std::vector<std::array<double, 3>> error_bounds(const Plan& plan, const Scene& scene,
                                                const std::vector<Sample>& samples);

// The same for a program already lowered (error_bounds(plan, ...) walks
// graph::lower(plan)); a test edits one to see the bound follow.
std::vector<std::array<double, 3>> error_bounds(const graph::Program& program, const Scene& scene,
                                                const std::vector<Sample>& samples);

}  // namespace phongc
