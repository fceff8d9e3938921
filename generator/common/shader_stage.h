#pragma once

namespace phongc {

// The two shaders phongc emits for a scene: the fragment shader a renderer
// uses, and the compute probe that evaluates the same lighting for testing.
enum class ShaderStage { Fragment, Compute };

}  // namespace phongc
