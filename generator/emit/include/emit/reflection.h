#pragma once
// The reflection JSON of one module (`phongc build --reflection FILE`): what a
// renderer binds it with, written from the same description the emitter
// declares it from (emit/interface.h, analyse/uniform_layout.h), so the two
// cannot disagree. A test compares it with what spirv-cross reads from the
// SPIR-V.
#include <string>

#include "analyse/plan.h"
#include "common/shader_stage.h"

namespace phongc {

// {
//   "stage": "vert" | "frag" | "comp", "entry_point": "main",
//   "descriptors": [{"set", "binding", "type": "uniform_buffer" |
//                    "combined_image_sampler" | "storage_buffer", "name",
//                    "size" (uniform buffers: the block's bytes)}],
//   "push_constants": [{"name", "offset", "size", "members"}] (the probe's; else []),
//   "vertex_inputs": [{"location", "name", "type", "format"}]      (vert only),
//   "fragment_outputs": [{"location", "name", "type", "format"}]   (frag only),
//   "values_block": the run-time values block, or null where the module reads none:
//                   {"block": "PhongcValues", "set", "binding", "size",
//                    "members": [{"name", "type", "offset", "size",
//                                 "array_count", "array_stride", "members"}]},
//   "transform_block": {"block": "PhongcTransform", "set", "binding", "size",
//                       "members": [{"name", "type", "offset", "size",
//                                    "matrix_stride", "matrix_layout"}]}  (vert only),
//   and, as before this file described the whole module, the values block's
//   own fields at the top level: "block" (its name, or null), "set",
//   "binding", "size", "members".
// }
// `format` is a VkFormat without its VK_FORMAT_ prefix. For comp, the
// descriptors are the probe ABI's (common/probe_abi.h), which the runner
// always binds, even a buffer the optimiser removed from a probe that never
// reads it (ambient_only's samples). Deterministic.
std::string emit_reflection(const Plan& plan, ShaderStage stage);

}  // namespace phongc
