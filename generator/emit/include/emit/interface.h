#pragma once
// What each shader of a plan declares at its boundary: stage inputs and
// outputs, descriptors and push constants. The emitter writes the GLSL
// declarations from it and the reflection JSON (emit/reflection.h) reports
// it, so a renderer is told exactly what the module declares.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "analyse/plan.h"
#include "common/shader_interface.h"
#include "common/shader_stage.h"

namespace phongc {

enum class DescriptorType { UniformBuffer, CombinedImageSampler, StorageBuffer };

// "uniform_buffer", "combined_image_sampler", "storage_buffer".
std::string_view descriptor_type_name(DescriptorType type);

struct Descriptor {
  std::uint32_t set = 0;
  std::uint32_t binding = 0;
  DescriptorType type = DescriptorType::UniformBuffer;
  std::string_view name;             // The block's name, or the sampler's.
  std::uint32_t size = 0;            // Bytes of a uniform buffer's block; 0 for the others.
  std::uint32_t count = 1;           // Descriptors at the binding: phongc declares no arrays of them.
  std::string_view image_dimension;  // A sampler's SPIR-V Dim ("2D"); empty for a buffer.
};

struct PushConstantRange {
  std::string_view name;  // The block's name.
  std::uint32_t offset = 0;
  std::uint32_t size = 0;
  std::vector<shader_interface::BlockMember> members;
};

struct StageInterface {
  ShaderStage stage = ShaderStage::Fragment;
  // At locations: vertex attributes, or the fragment shader's varyings; none for the probe.
  std::vector<shader_interface::Variable> inputs;
  // At locations: the vertex shader's varyings, or the fragment shader's colour.
  std::vector<shader_interface::Variable> outputs;
  std::vector<Descriptor> descriptors;  // By set, then binding.
  std::vector<PushConstantRange> push_constants;
};

// The fragment shader a renderer ships, or its capture variant
// (shader_interface.h kCapturePosition...), which writes the varyings it
// received to extra outputs. Other stages have one variant.
enum class FragmentVariant { Plain, Capture };

StageInterface stage_interface(const Plan& plan, ShaderStage stage, FragmentVariant variant = FragmentVariant::Plain);

}  // namespace phongc
