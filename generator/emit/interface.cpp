#include "emit/interface.h"

#include <algorithm>
#include <tuple>

#include "common/probe_abi.h"

namespace phongc {

namespace si = shader_interface;

std::string_view descriptor_type_name(DescriptorType type) {
  switch (type) {
    case DescriptorType::UniformBuffer: return "uniform_buffer";
    case DescriptorType::CombinedImageSampler: return "combined_image_sampler";
    case DescriptorType::StorageBuffer: return "storage_buffer";
  }
  return "uniform_buffer";
}

StageInterface stage_interface(const Plan& plan, ShaderStage stage, FragmentVariant variant) {
  StageInterface i;
  i.stage = stage;
  const bool texel = plan.takes_texel();
  const auto values = [&] {
    if (!plan.block.empty())
      i.descriptors.push_back({si::kMaterialSet,
                               si::kValuesBinding,
                               DescriptorType::UniformBuffer,
                               si::kValuesBlockName,
                               plan.block.size,
                               1,
                               {}});
  };
  switch (stage) {
    case ShaderStage::Vertex:
      i.inputs = {si::kPositionAttribute, si::kNormalAttribute};
      i.outputs = {si::kPositionVarying, si::kNormalVarying};
      if (texel) {
        i.inputs.push_back(si::kUvAttribute);
        i.outputs.push_back(si::kUvVarying);
      }
      i.descriptors.push_back({si::kTransformSet,
                               si::kTransformBinding,
                               DescriptorType::UniformBuffer,
                               si::kTransformBlockName,
                               si::kTransformBlockSize,
                               1,
                               {}});
      break;
    case ShaderStage::Fragment:
      i.inputs = {si::kPositionVarying, si::kNormalVarying};
      if (texel) i.inputs.push_back(si::kUvVarying);
      i.outputs = {si::kFragColor};
      if (variant == FragmentVariant::Capture) {
        i.outputs.push_back(si::kCapturePosition);
        i.outputs.push_back(si::kCaptureNormal);
        if (texel) i.outputs.push_back(si::kCaptureUv);
      }
      values();
      if (texel)
        i.descriptors.push_back({si::kMaterialSet, plan.texture_binding, DescriptorType::CombinedImageSampler,
                                 si::kTextureName, 0, 1, si::kTextureDimension});
      break;
    case ShaderStage::Compute:
      i.descriptors.push_back({si::kMaterialSet,
                               probe_abi::kSamplesBinding,
                               DescriptorType::StorageBuffer,
                               probe_abi::kSamplesBlockName,
                               0,
                               1,
                               {}});
      i.descriptors.push_back({si::kMaterialSet,
                               probe_abi::kColorsBinding,
                               DescriptorType::StorageBuffer,
                               probe_abi::kColorsBlockName,
                               0,
                               1,
                               {}});
      values();
      static_assert(sizeof(probe_abi::PushConstants) == 4);
      i.push_constants.push_back(
          {probe_abi::kPushConstantsName, 0, sizeof(probe_abi::PushConstants), {{"count", "uint", 0, 4, 0}}});
      break;
  }
  std::sort(i.descriptors.begin(), i.descriptors.end(), [](const Descriptor& a, const Descriptor& b) {
    return std::tie(a.set, a.binding) < std::tie(b.set, b.binding);
  });
  return i;
}

}  // namespace phongc
