#pragma once
#include <string_view>

namespace phongc {

// The shaders phongc emits for a scene: the fragment shader a renderer uses
// and the vertex shader that feeds it (common/shader_interface.h), and the
// compute probe that evaluates the same lighting for testing.
enum class ShaderStage { Fragment, Compute, Vertex };

// "frag", "comp", "vert": glslc's and spirv-cross's names, as --stage takes them.
constexpr std::string_view stage_name(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::Fragment: return "frag";
    case ShaderStage::Compute: return "comp";
    case ShaderStage::Vertex: return "vert";
  }
  return "frag";
}

}  // namespace phongc
