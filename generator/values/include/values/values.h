#pragma once
// Run-time values: the bytes of a plan's uniform block, from a scene's values.
// Sits between analyse (the layout) and run (the upload); reads no GLSL.
#include <cstddef>
#include <vector>

#include "analyse/uniform_layout.h"
#include "common/diagnostic.h"
#include "scene/ambient.h"
#include "scene/scene.h"

namespace phongc {

// The scene a shader built from `structure` computes when its block is filled
// from `values`: the run-time parts from `values`, the baked parts from
// `structure`. Refused, with the pointer at fault, when `values` does not fit
// the structure (another light count, an RGB constant where the shader was
// built for a scalar, a term the shader does not have).
Result<Scene> apply_values(const Scene& structure, const Scene& values);

// The std140 bytes of `block` for `scene` (an effective scene, as above, or
// any scene for the uber-shader). Arrays longer than the scene's lists are
// zero-filled; lights beyond an array are refused.
Result<std::vector<std::byte>> pack_values(const UniformBlock& block, const Scene& scene);

}  // namespace phongc
