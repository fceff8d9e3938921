#pragma once
// The values a walk starts from that no sample changes: the algorithm's
// literals and the scene's values, each as the shader holds it (baked and
// rounded into its width, or read from the fp32 block) beside the value it
// stands for. compile_walk computes each once per program and scene.
#include <cstddef>

#include "graph/graph.h"
#include "interval.h"
#include "scene/scene.h"

namespace phongc::bound {

Value literal_value(const graph::Expr& literal);

// Where a loop's body is compiled: the scene index of the light a value of
// the loop's light (LightRef::loop) is of, and its element in a baked loop's
// constant arrays.
struct LoopLight {
  std::size_t light = 0;
  std::size_t element = 0;
};

// Throws std::out_of_range for a light the scene does not have.
Value scene_value(const graph::Expr& scene_value, const Scene& scene, LoopLight loop);

}  // namespace phongc::bound
