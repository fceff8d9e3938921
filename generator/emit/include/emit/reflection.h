#pragma once
// The reflection JSON of one module (`phongc build --reflection FILE`): what a
// renderer binds it with and what it must enable first. The interface is
// written from the same description the emitter declares it from
// (emit/interface.h, analyse/uniform_layout.h), so the two cannot disagree;
// what only the compiled module says (the capabilities the optimiser left,
// the interpolation glslang decorated) is read from its SPIR-V
// (spirv/module.h), and each capability's device feature from the table the
// device check uses (spirv/capabilities.h). A test compares it with what
// spirv-cross reads from the SPIR-V; schemas/reflection.schema.json describes it.
#include <cstdint>
#include <span>
#include <string>

#include "analyse/plan.h"
#include "common/diagnostic.h"
#include "common/shader_stage.h"

namespace phongc {

// {
//   "stage": "vert" | "frag" | "comp", "entry_point": "main",
//   "capabilities": [{"capability": "Shader" | "Float16" | ...,
//                     "feature": null (every device has it) |
//                                {"name": "shaderFloat16", "struct": "VkPhysicalDeviceShaderFloat16Int8Features",
//                                 "extension": "VK_KHR_shader_float16_int8" | null (Vulkan 1.0),
//                                 "core_version": "1.2",
//                                 "core_struct": "VkPhysicalDeviceVulkan12Features" | null}}],
//   "extensions": ["SPV_..."] (the module's OpExtension names),
//   "descriptors": [{"set", "binding", "type": "uniform_buffer" |
//                    "combined_image_sampler" | "storage_buffer", "name",
//                    "size" (uniform buffers: the block's bytes), "count" (1),
//                    "image_dimension" (samplers: "2D")}],
//   "pipeline_layout": {"stages": the pipeline's stages (["vert", "frag"] or ["comp"]),
//                       "sets": [{"set", "empty", "bindings": [the descriptor's
//                                 fields less "set", with "stages" using it],
//                                 "note" (an empty set: why it is there)}]
//                       (every set from 0 to the highest either stage uses)},
//   "push_constants": [{"name", "offset", "size", "members"}] (the probe's; else []),
//   "vertex_inputs": [{"location", "name", "type", "format"}]      (vert only),
//   "vertex_outputs": [{..., "interpolation"}]                      (vert only),
//   "fragment_inputs": [{..., "interpolation"}]                     (frag only),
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
// "interpolation" is "smooth", "flat" or "noperspective", as the module
// decorates it; a varying the optimiser removed from the module is not listed.
// `format` is a VkFormat without its VK_FORMAT_ prefix. For comp, the
// descriptors are the probe ABI's (common/probe_abi.h), which the runner
// always binds, even a buffer the optimiser removed from a probe that never
// reads it (ambient_only's samples). Deterministic. `spirv` is the module
// built from `plan` for `stage`; one that does not read is refused (InvalidSpirv).
Result<std::string> emit_reflection(const Plan& plan, ShaderStage stage, std::span<const std::uint32_t> spirv);

}  // namespace phongc
