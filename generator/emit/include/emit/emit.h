#pragma once
// Stage 3, emit: Plan and its operation graph -> GLSL, rendered from
// templates/ (kainjow Mustache). The emitter follows the plan; every choice
// about the scene was made there, and the lighting code is the graph printed.
#include <string>

#include "analyse/plan.h"
#include "common/diagnostic.h"
#include "common/shader_stage.h"
#include "emit/interface.h"
#include "graph/graph.h"

namespace phongc {

// The fragment shader, the vertex shader that feeds it (fp32 in every tier;
// it depends on the plan only through Plan::takes_texel) or the compute probe
// for `plan`, whose lighting functions are `program` printed: the plan's own
// graph (graph::lower(plan)), lowered once by the caller and passed on to
// whatever else reads it (the bound walks the same object). Stage interfaces come from emit/interface.h. Deterministic:
// the same plan gives the same bytes. `variant` Capture (fragment only) gives the same fragment shader with the capture
// outputs of shader_interface.h added: their declarations and the statements writing them are the only lines that
// differ; every other line, the lighting code among them, is the plain variant's, byte for byte.
Result<std::string> emit_glsl(const Plan& plan, const graph::Program& program, ShaderStage stage,
                              FragmentVariant variant = FragmentVariant::Plain);

}  // namespace phongc
