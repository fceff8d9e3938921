#pragma once
// Plan -> Program: every operation the shader performs, in the order and
// the width it performs them (graph/graph.h). The emitter prints exactly
// this; the bound walks exactly this.
#include "analyse/plan.h"
#include "graph/graph.h"

namespace phongc::graph {

Program lower(const Plan& plan);

}  // namespace phongc::graph
