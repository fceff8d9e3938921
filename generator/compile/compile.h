#pragma once
// Stage 4, compile: GLSL -> SPIR-V with glslang's C++ API, in process.
#include <cstdint>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/shader_stage.h"
#include "common/target_env.h"

namespace phongc {

// Compiles one GLSL 450 translation unit. Errors are internal errors (the
// GLSL is generated), carrying glslang's log with the offending source line.
// Thread-compatible: glslang's process-wide tables are set up once, on first use.
Result<std::vector<std::uint32_t>> compile_glsl(const std::string& glsl, ShaderStage stage,
                                                TargetEnv env = kDefaultTargetEnv);

}  // namespace phongc
