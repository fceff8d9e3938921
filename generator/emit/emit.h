#pragma once
// Stage 3, emit: Plan -> GLSL, rendered from templates/ (kainjow Mustache).
// The emitter follows the plan; every choice about the scene was made there.
#include <string>

#include "analyse/plan.h"
#include "common/diagnostic.h"
#include "common/shader_stage.h"

namespace phongc {

// The fragment shader, the vertex shader that feeds it (fp32 in every tier;
// it depends on the plan only through Plan::takes_texel) or the compute probe
// for `plan`. Stage interfaces come from emit/interface.h. Deterministic: the
// same plan gives the same bytes.
Result<std::string> emit_glsl(const Plan& plan, ShaderStage stage);

}  // namespace phongc
