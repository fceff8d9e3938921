#pragma once
// The built-in samples `phongc check` shades: ordinary surfaces plus the
// degenerate points whose behaviour docs/scene-format.md fixes.
#include <vector>

#include "scene/scene.h"

namespace phongc {

// Deterministic (no RNG whose sequence could differ between standard
// libraries): a Fibonacci sphere of radius 1 with outward normals of varied
// length, a floor plane at y = -1, and one sample at every point light, one
// at the camera, and one with a zero normal. Texel colours vary in [0, 1].
std::vector<Sample> sample_spread(const Scene& scene);

// The i-th of `count` points spread evenly over the unit sphere, from +y to
// -y (a Fibonacci sphere: each a golden angle round from the last), in
// double: the spread's sphere and the benchmarks' timing samples.
Vec3 fibonacci_point(std::size_t i, std::size_t count);

}  // namespace phongc
