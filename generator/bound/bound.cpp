#include "bound/bound.h"

#include "graph/lower.h"
#include "walk.h"

namespace phongc {

std::vector<std::array<double, 3>> error_bounds(const Plan& plan, const Scene& scene,
                                                const std::vector<Sample>& samples) {
  return error_bounds(graph::lower(plan), scene, samples);
}

// Compiled once for the program and scene (bound/walk.h), run per sample.
std::vector<std::array<double, 3>> error_bounds(const graph::Program& program, const Scene& scene,
                                                const std::vector<Sample>& samples) {
  std::vector<std::array<double, 3>> out;
  if (samples.empty()) return out;  // Nothing to walk: nor anything to refuse.
  const bound::CompiledWalk walk = bound::compile_walk(program, scene);
  bound::WalkState state(walk);
  out.reserve(samples.size());
  for (const Sample& s : samples) out.push_back(state.bounds_at(s));
  return out;
}

}  // namespace phongc
