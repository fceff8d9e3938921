#include "run/render.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vulkan/vulkan_raii.hpp>

#include "run/device.h"
#include "run/memory.h"
#include "run/spirv_check.h"
#include "run/timestamps.h"
#include "run/validation.h"
#include "run/vulkan_call.h"

namespace phongc {
namespace {

namespace si = shader_interface;
using run_detail::create_device_image;
using run_detail::create_host_buffer;
using run_detail::DeviceImage;
using run_detail::HostBuffer;
using run_detail::vk_call;

constexpr vk::Format kAttachmentFormat = vk::Format::eR32G32B32A32Sfloat;
constexpr vk::Format kTextureFormat = vk::Format::eR32G32B32A32Sfloat;
constexpr vk::DeviceSize kTexelBytes = 4 * sizeof(float);
constexpr vk::DeviceSize kMinValuesBytes = 256;

template <class T>
void upload(HostBuffer& buffer, const std::vector<T>& data) {
  if (!data.empty()) std::memcpy(buffer.mapped, data.data(), data.size() * sizeof(T));
}

// Everything one draw creates, declared in creation order so C++ destroys
// it in reverse: the pipeline before its layout, sets before their pool,
// views before images before memory.
struct Frame {
  // Geometry and uniform buffers, host-visible.
  HostBuffer positions, normals, uvs, indices, transform, values;
  // The texture, its staging buffer and its sampler.
  HostBuffer staging;
  DeviceImage texture;
  vk::raii::Sampler sampler{nullptr};
  // The colour attachment and each capture, their read-back buffers, depth.
  std::vector<DeviceImage> targets;
  std::vector<HostBuffer> readbacks;
  DeviceImage depth;
  // Set 0: the material (values block, texture); set 1: the transform.
  vk::raii::DescriptorSetLayout material_layout{nullptr};
  vk::raii::DescriptorSetLayout transform_layout{nullptr};
  vk::raii::PipelineLayout pipeline_layout{nullptr};
  vk::raii::DescriptorPool pool{nullptr};
  vk::raii::DescriptorSet material_set{nullptr};
  vk::raii::DescriptorSet transform_set{nullptr};
  vk::raii::Pipeline pipeline{nullptr};
  PipelineCreation pipeline_creation;
};

// The descriptors of set 0 a job binds, and of set 1: what spirv_check
// holds each module to and what the layouts are made of.
std::vector<run_detail::LayoutDescriptor> material_descriptors(const RenderJob& job) {
  std::vector<run_detail::LayoutDescriptor> out;
  if (!job.values.empty())
    out.push_back({si::kMaterialSet, si::kValuesBinding, run_detail::DescriptorKind::UniformBuffer});
  if (job.texture)
    out.push_back({si::kMaterialSet, job.texture->binding, run_detail::DescriptorKind::CombinedImageSampler});
  return out;
}
const std::vector<run_detail::LayoutDescriptor> kTransformDescriptors{
    {si::kTransformSet, si::kTransformBinding, run_detail::DescriptorKind::UniformBuffer}};

}  // namespace

// The device comes first, so C++ destroys it last. Once the device is
// broken the whole Impl is abandoned, never destroyed (run_detail::retire).
struct Renderer::Impl {
  std::shared_ptr<run_detail::Device> d;  // Shared with probe_runner()'s.
  // Read by run_detail::guarded(); they live in the device.
  run_detail::ValidationLog* validation = nullptr;
  std::optional<std::string>& broken;
  // The longest a pipeline creation or a submission may take (set_timeout).
  std::chrono::nanoseconds timeout = kDefaultDeviceTimeout;
  vk::Format depth_format = vk::Format::eUndefined;
  // Around the draw, for time_draws (unavailable where the queue has no timestamps).
  std::optional<run_detail::Timestamps> timestamps;
  // A frame whose draw timed out: still in use by the device, so it is
  // abandoned with the Impl.
  std::vector<std::unique_ptr<Frame>> in_flight;

  explicit Impl(std::shared_ptr<run_detail::Device> device)
      : d(std::move(device)), validation(d->validation.get()), broken(d->broken) {}
  ~Impl() { d->wait_idle(); }

  // The renderer's objects on `device`.
  static Result<std::unique_ptr<Impl>> open(std::shared_ptr<run_detail::Device> device);

  bool supports(vk::Format format, vk::FormatFeatureFlags features) const {
    return (d->physical_device.getFormatProperties(format).optimalTilingFeatures & features) == features;
  }
  std::optional<Diagnostic> check(const RenderJob& job) const;
  std::optional<Diagnostic> check_device(const RenderJob& job) const;
  void create_geometry(Frame& f, const RenderJob& job) const;
  void create_targets(Frame& f, const RenderJob& job) const;
  void create_texture(Frame& f, const RenderTexture& texture) const;
  void create_descriptors(Frame& f, const RenderJob& job) const;
  void create_pipeline(Frame& f, const RenderJob& job, const std::string& vertex_entry,
                       const std::string& fragment_entry) const;
  void record_texture_upload(const Frame& f, const RenderTexture& texture) const;
  // Draws the mesh's first `indices` indices (all of them by default).
  void record_draw(const Frame& f, const RenderJob& job, bool timed, std::optional<std::uint32_t> indices = {}) const;
  void record_read_back(const Frame& f, const RenderJob& job) const;
  RenderedImage read_back(const Frame& f, const RenderJob& job) const;
  // Checks `job` and its modules, creates everything its draws use and
  // makes the pipeline's first use: the texture's upload and one triangle
  // (PipelineCreation::first_use_seconds).
  Result<std::unique_ptr<Frame>> prepare(const RenderJob& job);
  // Records with `record`, submits and waits; returns the host's time from
  // submit to the end of the wait. A submission that does not finish keeps
  // `frame` alive (in_flight), marks the device broken, throws.
  template <class Record>
  double submit(std::unique_ptr<Frame>& frame, Record record);
  Result<RenderedImage> render(const RenderJob& job);
  Result<DeviceTiming> time_draws(const RenderJob& job, int warmup, int repetitions);
};

// What the device must offer for this job: dynamic rendering, the formats,
// the attachment count, the image size, the values block's size.
std::optional<Diagnostic> Renderer::Impl::check_device(const RenderJob& job) const {
  const auto unsupported = [this](std::string why) { return make<diag::RenderUnsupported>(d->name, std::move(why)); };
  if (!d->dynamic_rendering) return unsupported("it does not offer dynamicRendering (Vulkan 1.3)");
  using F = vk::FormatFeatureFlagBits;
  if (!supports(kAttachmentFormat, F::eColorAttachment | F::eTransferSrc))
    return unsupported("R32G32B32A32_SFLOAT is not a colour attachment format there");
  if (job.texture && !supports(kTextureFormat, F::eSampledImage | F::eTransferDst))
    return unsupported("R32G32B32A32_SFLOAT cannot be sampled there");
  if (job.texture && job.texture->filter == TextureFilter::Linear &&
      !supports(kTextureFormat, F::eSampledImageFilterLinear))
    return unsupported("R32G32B32A32_SFLOAT cannot be sampled with linear filtering there");
  if (depth_format == vk::Format::eUndefined) return unsupported("it has no depth attachment format phongc uses");
  const vk::PhysicalDeviceLimits& limits = d->limits;
  const std::uint32_t outputs = 1 + job.captures;
  if (outputs > limits.maxColorAttachments || outputs > limits.maxFragmentOutputAttachments)
    return unsupported(fmt::format("it takes {} colour attachments, not {}", limits.maxColorAttachments, outputs));
  if (job.width > limits.maxFramebufferWidth || job.height > limits.maxFramebufferHeight ||
      std::max(job.width, job.height) > limits.maxImageDimension2D)
    return unsupported(fmt::format("{}x{} is larger than its framebuffers ({}x{})", job.width, job.height,
                                   limits.maxFramebufferWidth, limits.maxFramebufferHeight));
  if (job.values.size() > limits.maxUniformBufferRange)
    return make<diag::DeviceLimit>(fmt::format(
        "{} bytes of run-time values do not fit the uniform buffer at binding {} on \"{}\": maxUniformBufferRange is "
        "{} bytes",
        job.values.size(), si::kValuesBinding, d->name, limits.maxUniformBufferRange));
  if (job.texture && std::max(job.texture->width, job.texture->height) > limits.maxImageDimension2D)
    return unsupported(
        fmt::format("a {}x{} texture is larger than its images", job.texture->width, job.texture->height));
  return std::nullopt;
}

// The job itself (misuse is a phongc bug), then the device.
std::optional<Diagnostic> Renderer::Impl::check(const RenderJob& job) const {
  const Mesh* mesh = job.mesh;
  if (mesh == nullptr || mesh->indices.empty() || mesh->indices.size() % 3 != 0)
    return make<diag::Misuse>("render needs a mesh with at least one triangle");
  if (mesh->normals.size() != mesh->positions.size() || (job.uv && mesh->uvs.size() != mesh->positions.size()))
    return make<diag::Misuse>("render needs one normal (and with uv, one uv) per position");
  if (*std::max_element(mesh->indices.begin(), mesh->indices.end()) >= mesh->positions.size())
    return make<diag::Misuse>("the mesh has an index past its vertices");
  if (job.width == 0 || job.height == 0) return make<diag::Misuse>("render needs a width and a height of at least 1");
  if (job.texture) {
    const RenderTexture& t = *job.texture;
    if (t.width == 0 || t.height == 0 || t.texels.size() != std::size_t{t.width} * t.height)
      return make<diag::Misuse>("a texture needs width * height texels, at least one");
    if (!job.values.empty() && t.binding == si::kValuesBinding)
      return make<diag::Misuse>(fmt::format("the texture's binding {} is the values block's", t.binding));
  }
  return check_device(job);
}

void Renderer::Impl::create_geometry(Frame& f, const RenderJob& job) const {
  const Mesh& mesh = *job.mesh;
  constexpr auto kVertex = vk::BufferUsageFlagBits::eVertexBuffer;
  const auto buffer = [this](vk::DeviceSize size, vk::BufferUsageFlags usage) {
    return create_host_buffer(d->device, d->memory_properties, size, usage);
  };
  f.positions = buffer(mesh.positions.size() * sizeof(mesh.positions[0]), kVertex);
  upload(f.positions, mesh.positions);
  f.normals = buffer(mesh.normals.size() * sizeof(mesh.normals[0]), kVertex);
  upload(f.normals, mesh.normals);
  if (job.uv) {
    f.uvs = buffer(mesh.uvs.size() * sizeof(mesh.uvs[0]), kVertex);
    upload(f.uvs, mesh.uvs);
  }
  f.indices = buffer(mesh.indices.size() * sizeof(std::uint32_t), vk::BufferUsageFlagBits::eIndexBuffer);
  upload(f.indices, mesh.indices);
  f.transform = buffer(sizeof(si::Transform), vk::BufferUsageFlagBits::eUniformBuffer);
  std::memcpy(f.transform.mapped, &job.transform, sizeof(si::Transform));
  if (!job.values.empty()) {
    // Zero past the values, as the probe runner does: a larger block reads zeros.
    const vk::DeviceSize size = std::max<vk::DeviceSize>((job.values.size() + 15) / 16 * 16, kMinValuesBytes);
    f.values = buffer(size, vk::BufferUsageFlagBits::eUniformBuffer);
    std::memset(f.values.mapped, 0, size);
    upload(f.values, job.values);
  }
}

void Renderer::Impl::create_targets(Frame& f, const RenderJob& job) const {
  const vk::Extent2D extent(job.width, job.height);
  using U = vk::ImageUsageFlagBits;
  for (std::uint32_t i = 0; i <= job.captures; ++i) {
    f.targets.push_back(create_device_image(d->device, d->memory_properties, kAttachmentFormat, extent,
                                            U::eColorAttachment | U::eTransferSrc, vk::ImageAspectFlagBits::eColor));
    f.readbacks.push_back(create_host_buffer(d->device, d->memory_properties,
                                             vk::DeviceSize{job.width} * job.height * kTexelBytes,
                                             vk::BufferUsageFlagBits::eTransferDst,
                                             vk::MemoryPropertyFlagBits::eHostCached));  // Read by the host.
  }
  f.depth = create_device_image(d->device, d->memory_properties, depth_format, extent, U::eDepthStencilAttachment,
                                vk::ImageAspectFlagBits::eDepth);
}

void Renderer::Impl::create_texture(Frame& f, const RenderTexture& texture) const {
  f.staging = create_host_buffer(d->device, d->memory_properties, texture.texels.size() * kTexelBytes,
                                 vk::BufferUsageFlagBits::eTransferSrc);
  upload(f.staging, texture.texels);
  using U = vk::ImageUsageFlagBits;
  f.texture =
      create_device_image(d->device, d->memory_properties, kTextureFormat, vk::Extent2D(texture.width, texture.height),
                          U::eSampled | U::eTransferDst, vk::ImageAspectFlagBits::eColor);
  constexpr auto kClamp = vk::SamplerAddressMode::eClampToEdge;
  const vk::Filter filter = texture.filter == TextureFilter::Linear ? vk::Filter::eLinear : vk::Filter::eNearest;
  const vk::SamplerCreateInfo info({}, filter, filter, vk::SamplerMipmapMode::eNearest, kClamp, kClamp, kClamp, 0.0f,
                                   VK_FALSE, 1.0f, VK_FALSE, vk::CompareOp::eNever, 0.0f, 0.0f,
                                   vk::BorderColor::eFloatTransparentBlack, VK_FALSE);
  f.sampler = vk_call("vkCreateSampler", [&] { return vk::raii::Sampler(d->device, info); });
}

void Renderer::Impl::create_descriptors(Frame& f, const RenderJob& job) const {
  const vk::raii::Device& device = d->device;
  std::vector<vk::DescriptorSetLayoutBinding> material;
  for (const auto& m : material_descriptors(job)) {
    const auto type = m.kind == run_detail::DescriptorKind::UniformBuffer ? vk::DescriptorType::eUniformBuffer
                                                                          : vk::DescriptorType::eCombinedImageSampler;
    material.emplace_back(m.binding, type, 1, vk::ShaderStageFlagBits::eFragment);
  }
  const vk::DescriptorSetLayoutBinding transform(si::kTransformBinding, vk::DescriptorType::eUniformBuffer, 1,
                                                 vk::ShaderStageFlagBits::eVertex);
  f.material_layout = vk_call("vkCreateDescriptorSetLayout", [&] {
    return vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, material));
  });
  f.transform_layout = vk_call("vkCreateDescriptorSetLayout", [&] {
    return vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, transform));
  });
  static_assert(si::kMaterialSet == 0 && si::kTransformSet == 1);
  const std::array<vk::DescriptorSetLayout, 2> layouts{*f.material_layout, *f.transform_layout};
  f.pipeline_layout = vk_call("vkCreatePipelineLayout", [&] {
    return vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, layouts));
  });
  const std::array<vk::DescriptorPoolSize, 2> sizes{
      {{vk::DescriptorType::eUniformBuffer, 2}, {vk::DescriptorType::eCombinedImageSampler, 1}}};
  f.pool = vk_call("vkCreateDescriptorPool", [&] {
    return vk::raii::DescriptorPool(
        device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 2, sizes));
  });
  vk_call("vkAllocateDescriptorSets", [&] {
    vk::raii::DescriptorSets sets(device, vk::DescriptorSetAllocateInfo(*f.pool, layouts));
    f.material_set = std::move(sets[0]);
    f.transform_set = std::move(sets[1]);
  });
  const vk::DescriptorBufferInfo transform_info(*f.transform.buffer, 0, sizeof(si::Transform));
  const vk::DescriptorBufferInfo values_info(*f.values.buffer, 0, (job.values.size() + 15) / 16 * 16);
  const vk::DescriptorImageInfo texture_info(*f.sampler, *f.texture.view, vk::ImageLayout::eShaderReadOnlyOptimal);
  std::vector<vk::WriteDescriptorSet> writes{
      {*f.transform_set, si::kTransformBinding, 0, vk::DescriptorType::eUniformBuffer, nullptr, transform_info}};
  if (!job.values.empty())
    writes.push_back(
        {*f.material_set, si::kValuesBinding, 0, vk::DescriptorType::eUniformBuffer, nullptr, values_info});
  if (job.texture)
    writes.push_back(
        {*f.material_set, job.texture->binding, 0, vk::DescriptorType::eCombinedImageSampler, texture_info, nullptr});
  device.updateDescriptorSets(writes, nullptr);
}

namespace {

// What a graphics pipeline is made of, by value: it is created on
// create_pipeline_within's thread.
struct GraphicsPipelineInputs {
  std::vector<std::uint32_t> vertex_spirv, fragment_spirv;
  std::string vertex_entry, fragment_entry;
  bool uv = false;
  std::uint32_t width = 0, height = 0, captures = 0;
  vk::Format depth_format = vk::Format::eUndefined;
  vk::PipelineLayout layout;
};

// Fixed-function state: triangles, no culling (a mesh seen from inside or a
// floor from below still shows), depth test LESS with writes, no blending.
// The modules are made and destroyed with the pipeline (which does not need
// them once created). (Long: one create-info per pipeline stage, each a few
// lines.)
run_detail::TimedPipeline create_graphics_pipeline(const vk::raii::Device& device, const vk::raii::PipelineCache& cache,
                                                   const GraphicsPipelineInputs& in) {
  const vk::raii::ShaderModule vertex = vk_call("vkCreateShaderModule", [&] {
    return vk::raii::ShaderModule(device, vk::ShaderModuleCreateInfo({}, in.vertex_spirv));
  });
  const vk::raii::ShaderModule fragment = vk_call("vkCreateShaderModule", [&] {
    return vk::raii::ShaderModule(device, vk::ShaderModuleCreateInfo({}, in.fragment_spirv));
  });
  const std::array<vk::PipelineShaderStageCreateInfo, 2> stages{{
      {{}, vk::ShaderStageFlagBits::eVertex, *vertex, in.vertex_entry.c_str()},
      {{}, vk::ShaderStageFlagBits::eFragment, *fragment, in.fragment_entry.c_str()},
  }};
  std::vector<vk::VertexInputBindingDescription> bindings{{0, sizeof(float) * 3}, {1, sizeof(float) * 3}};
  std::vector<vk::VertexInputAttributeDescription> attributes{
      {si::kPositionAttribute.location, 0, vk::Format::eR32G32B32Sfloat, 0},
      {si::kNormalAttribute.location, 1, vk::Format::eR32G32B32Sfloat, 0}};
  if (in.uv) {
    bindings.push_back({2, sizeof(float) * 2});
    attributes.push_back({si::kUvAttribute.location, 2, vk::Format::eR32G32Sfloat, 0});
  }
  const vk::PipelineVertexInputStateCreateInfo vertex_input({}, bindings, attributes);
  const vk::PipelineInputAssemblyStateCreateInfo assembly({}, vk::PrimitiveTopology::eTriangleList);
  const vk::Viewport viewport(0, 0, static_cast<float>(in.width), static_cast<float>(in.height), 0, 1);
  const vk::Rect2D scissor({0, 0}, {in.width, in.height});
  const vk::PipelineViewportStateCreateInfo viewports({}, viewport, scissor);
  vk::PipelineRasterizationStateCreateInfo raster;
  raster.setCullMode(vk::CullModeFlagBits::eNone).setFrontFace(vk::FrontFace::eCounterClockwise).setLineWidth(1.0f);
  const vk::PipelineMultisampleStateCreateInfo multisample({}, vk::SampleCountFlagBits::e1);
  const vk::PipelineDepthStencilStateCreateInfo depth({}, VK_TRUE, VK_TRUE, vk::CompareOp::eLess);
  using C = vk::ColorComponentFlagBits;
  vk::PipelineColorBlendAttachmentState no_blend;
  no_blend.setColorWriteMask(C::eR | C::eG | C::eB | C::eA);
  const std::vector<vk::PipelineColorBlendAttachmentState> blends(1 + in.captures, no_blend);
  const vk::PipelineColorBlendStateCreateInfo blend({}, VK_FALSE, vk::LogicOp::eCopy, blends);
  const std::vector<vk::Format> formats(1 + in.captures, kAttachmentFormat);
  const vk::PipelineRenderingCreateInfo rendering(0, formats, in.depth_format);
  vk::GraphicsPipelineCreateInfo info({}, stages, &vertex_input, &assembly, nullptr, &viewports, &raster, &multisample,
                                      &depth, &blend, nullptr, in.layout);
  info.pNext = &rendering;
  return run_detail::time_creation("vkCreateGraphicsPipelines",
                                   [&] { return vk::raii::Pipeline(device, cache, info); });
}

}  // namespace

void Renderer::Impl::create_pipeline(Frame& f, const RenderJob& job, const std::string& vertex_entry,
                                     const std::string& fragment_entry) const {
  GraphicsPipelineInputs inputs{job.vertex_spirv, job.fragment_spirv, vertex_entry, fragment_entry, job.uv,
                                job.width,        job.height,         job.captures, depth_format,   *f.pipeline_layout};
  const std::size_t key =
      run_detail::stages_key({{&job.vertex_spirv, &vertex_entry}, {&job.fragment_spirv, &fragment_entry}});
  auto created = run_detail::create_pipeline_within(
      d, timeout, "creating the graphics pipeline", key,
      [inputs = std::move(inputs)](const vk::raii::Device& device, const vk::raii::PipelineCache& cache) {
        return create_graphics_pipeline(device, cache, inputs);
      });
  f.pipeline = std::move(created.pipeline);
  f.pipeline_creation = created.creation;
}

namespace {

vk::ImageMemoryBarrier image_barrier(vk::Image image, vk::AccessFlags from, vk::AccessFlags to,
                                     vk::ImageLayout old_layout, vk::ImageLayout new_layout,
                                     vk::ImageAspectFlags aspect = vk::ImageAspectFlagBits::eColor) {
  return vk::ImageMemoryBarrier(from, to, old_layout, new_layout, VK_QUEUE_FAMILY_IGNORED, VK_QUEUE_FAMILY_IGNORED,
                                image, vk::ImageSubresourceRange(aspect, 0, 1, 0, 1));
}

}  // namespace

void Renderer::Impl::record_texture_upload(const Frame& f, const RenderTexture& texture) const {
  const vk::raii::CommandBuffer& commands = d->command_buffer;
  using A = vk::AccessFlagBits;
  using L = vk::ImageLayout;
  using S = vk::PipelineStageFlagBits;
  commands.pipelineBarrier(
      S::eTopOfPipe, S::eTransfer, {}, nullptr, nullptr,
      image_barrier(*f.texture.image, {}, A::eTransferWrite, L::eUndefined, L::eTransferDstOptimal));
  const vk::BufferImageCopy copy(0, 0, 0, vk::ImageSubresourceLayers(vk::ImageAspectFlagBits::eColor, 0, 0, 1),
                                 {0, 0, 0}, vk::Extent3D(texture.width, texture.height, 1));
  commands.copyBufferToImage(*f.staging.buffer, *f.texture.image, L::eTransferDstOptimal, copy);
  commands.pipelineBarrier(S::eTransfer, S::eFragmentShader, {}, nullptr, nullptr,
                           image_barrier(*f.texture.image, A::eTransferWrite, A::eShaderRead, L::eTransferDstOptimal,
                                         L::eShaderReadOnlyOptimal));
}

void Renderer::Impl::record_draw(const Frame& f, const RenderJob& job, bool timed,
                                 std::optional<std::uint32_t> indices) const {
  const vk::raii::CommandBuffer& commands = d->command_buffer;
  using A = vk::AccessFlagBits;
  using L = vk::ImageLayout;
  using S = vk::PipelineStageFlagBits;
  if (timed) timestamps->record_start(commands);
  std::vector<vk::ImageMemoryBarrier> to_attachment;
  for (const DeviceImage& target : f.targets)
    to_attachment.push_back(
        image_barrier(*target.image, {}, A::eColorAttachmentWrite, L::eUndefined, L::eColorAttachmentOptimal));
  commands.pipelineBarrier(S::eTopOfPipe, S::eColorAttachmentOutput, {}, nullptr, nullptr, to_attachment);
  commands.pipelineBarrier(
      S::eTopOfPipe, S::eEarlyFragmentTests | S::eLateFragmentTests, {}, nullptr, nullptr,
      image_barrier(*f.depth.image, {}, A::eDepthStencilAttachmentRead | A::eDepthStencilAttachmentWrite, L::eUndefined,
                    L::eDepthStencilAttachmentOptimal, vk::ImageAspectFlagBits::eDepth));
  std::vector<vk::RenderingAttachmentInfo> colors;
  for (const DeviceImage& target : f.targets)
    colors.emplace_back(*target.view, L::eColorAttachmentOptimal, vk::ResolveModeFlagBits::eNone, nullptr,
                        L::eUndefined, vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eStore,
                        vk::ClearValue(vk::ClearColorValue(std::array<float, 4>{0, 0, 0, 0})));
  const vk::RenderingAttachmentInfo depth(*f.depth.view, L::eDepthStencilAttachmentOptimal,
                                          vk::ResolveModeFlagBits::eNone, nullptr, L::eUndefined,
                                          vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eDontCare,
                                          vk::ClearValue(vk::ClearDepthStencilValue(1.0f, 0)));
  const vk::RenderingInfo rendering({}, vk::Rect2D({0, 0}, {job.width, job.height}), 1, 0, colors, &depth);
  commands.beginRendering(rendering);
  commands.bindPipeline(vk::PipelineBindPoint::eGraphics, *f.pipeline);
  const std::array<vk::DescriptorSet, 2> sets{*f.material_set, *f.transform_set};
  commands.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *f.pipeline_layout, 0, sets, nullptr);
  std::vector<vk::Buffer> buffers{*f.positions.buffer, *f.normals.buffer};
  if (job.uv) buffers.push_back(*f.uvs.buffer);
  const std::vector<vk::DeviceSize> offsets(buffers.size(), 0);
  commands.bindVertexBuffers(0, buffers, offsets);
  commands.bindIndexBuffer(*f.indices.buffer, 0, vk::IndexType::eUint32);
  commands.drawIndexed(indices.value_or(static_cast<std::uint32_t>(job.mesh->indices.size())), 1, 0, 0, 0);
  commands.endRendering();
  if (timed) timestamps->record_end(commands);
}

void Renderer::Impl::record_read_back(const Frame& f, const RenderJob& job) const {
  const vk::raii::CommandBuffer& commands = d->command_buffer;
  using A = vk::AccessFlagBits;
  using L = vk::ImageLayout;
  using S = vk::PipelineStageFlagBits;
  std::vector<vk::ImageMemoryBarrier> to_transfer;
  for (const DeviceImage& target : f.targets)
    to_transfer.push_back(image_barrier(*target.image, A::eColorAttachmentWrite, A::eTransferRead,
                                        L::eColorAttachmentOptimal, L::eTransferSrcOptimal));
  commands.pipelineBarrier(S::eColorAttachmentOutput, S::eTransfer, {}, nullptr, nullptr, to_transfer);
  const vk::BufferImageCopy copy(0, 0, 0, vk::ImageSubresourceLayers(vk::ImageAspectFlagBits::eColor, 0, 0, 1),
                                 {0, 0, 0}, vk::Extent3D(job.width, job.height, 1));
  for (std::size_t i = 0; i < f.targets.size(); ++i)
    commands.copyImageToBuffer(*f.targets[i].image, L::eTransferSrcOptimal, *f.readbacks[i].buffer, copy);
  // The copies must be visible to the host's reads.
  const vk::MemoryBarrier to_host(A::eTransferWrite, A::eHostRead);
  commands.pipelineBarrier(S::eTransfer, S::eHost, {}, to_host, nullptr, nullptr);
}

RenderedImage Renderer::Impl::read_back(const Frame& f, const RenderJob& job) const {
  RenderedImage image;
  image.width = job.width;
  image.height = job.height;
  image.pipeline_creation = f.pipeline_creation;
  const std::size_t pixels = std::size_t{job.width} * job.height;
  for (const HostBuffer& buffer : f.readbacks) {
    std::vector<std::array<float, 4>> texels(pixels);
    std::memcpy(texels.data(), buffer.mapped, pixels * kTexelBytes);
    image.attachments.push_back(std::move(texels));
  }
  return image;
}

Result<std::unique_ptr<Frame>> Renderer::Impl::prepare(const RenderJob& job) {
  if (auto error = check(job)) return *error;
  auto vertex = run_detail::check_graphics_spirv(job.vertex_spirv, d->shader_support, run_detail::GraphicsStage::Vertex,
                                                 kTransformDescriptors);
  if (!vertex) return vertex.errors();
  auto fragment = run_detail::check_graphics_spirv(job.fragment_spirv, d->shader_support,
                                                   run_detail::GraphicsStage::Fragment, material_descriptors(job));
  if (!fragment) return fragment.errors();

  auto frame = std::make_unique<Frame>();
  create_geometry(*frame, job);
  create_targets(*frame, job);
  if (job.texture) create_texture(*frame, *job.texture);
  create_descriptors(*frame, job);
  try {
    create_pipeline(*frame, job, vertex->entry_point, fragment->entry_point);
  } catch (...) {
    // A creation past its timeout still uses the frame's pipeline layout.
    if (broken) in_flight.push_back(std::move(frame));
    throw;
  }
  // The upload is set-up, not part of a frame; the triangle is the
  // pipeline's first use, where a driver may compile.
  const double first_use = submit(frame, [&](const Frame& f) {
    if (job.texture) record_texture_upload(f, *job.texture);
    record_draw(f, job, /*timed=*/false, /*indices=*/3);
  });
  frame->pipeline_creation.first_use_seconds = first_use;
  return frame;
}

template <class Record>
double Renderer::Impl::submit(std::unique_ptr<Frame>& frame, Record record) {
  d->begin_commands();
  record(*frame);
  const auto waited = d->submit_and_wait(timeout);
  if (waited.result != vk::Result::eSuccess) {
    // Still running: keep what it uses alive and stop using this device.
    in_flight.push_back(std::move(frame));
    broken = fmt::format("a draw {} ({})", run_detail::not_finished(*d, timeout), vk::to_string(waited.result));
    throw std::runtime_error(*broken);
  }
  return waited.host.count();
}

Result<RenderedImage> Renderer::Impl::render(const RenderJob& job) {
  auto frame = prepare(job);
  if (!frame) return frame.errors();
  submit(*frame, [&](const Frame& f) {
    record_draw(f, job, /*timed=*/false);
    record_read_back(f, job);
  });
  return read_back(**frame, job);
}

Result<DeviceTiming> Renderer::Impl::time_draws(const RenderJob& job, int warmup, int repetitions) {
  if (repetitions <= 0)
    return make<diag::Misuse>(fmt::format("time_draws needs at least one timed repetition, got {}", repetitions));
  if (warmup < 0) return make<diag::Misuse>(fmt::format("time_draws needs warmup >= 0, got {}", warmup));
  auto frame = prepare(job);
  if (!frame) return frame.errors();
  const bool gpu_timed = timestamps->available();
  DeviceTiming timing;
  timing.clock = gpu_timed ? "gpu timestamps" : "host wall clock";
  timing.pipeline_creation = (*frame)->pipeline_creation;
  for (int i = 0; i < warmup + repetitions; ++i) {
    const bool timed = i >= warmup;
    const auto start = std::chrono::steady_clock::now();
    submit(*frame, [&](const Frame& f) { record_draw(f, job, timed && gpu_timed); });
    if (!timed) continue;
    timing.seconds.push_back(gpu_timed
                                 ? timestamps->seconds()
                                 : std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return timing;
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() { run_detail::retire(impl_); }

Result<std::unique_ptr<Renderer>> Renderer::open(const std::string& device_filter, std::optional<bool> validation) {
  auto device = run_detail::open_device(device_filter, validation, run_detail::QueueUse::GraphicsAndCompute);
  if (!device) return device.errors();
  auto impl = Impl::open(std::move(*device));
  if (!impl) return impl.errors();
  return std::unique_ptr<Renderer>(new Renderer(std::move(*impl)));
}

Result<std::unique_ptr<Renderer::Impl>> Renderer::Impl::open(std::shared_ptr<run_detail::Device> device) {
  auto impl = std::make_unique<Impl>(std::move(device));
  try {
    impl->timestamps.emplace(*impl->d);
  } catch (const std::exception& e) {
    return make<diag::NoDevice>(e.what());
  }
  using F = vk::FormatFeatureFlagBits;
  for (const vk::Format format : {vk::Format::eD32Sfloat, vk::Format::eX8D24UnormPack32, vk::Format::eD16Unorm}) {
    if (impl->supports(format, F::eDepthStencilAttachment)) {
      impl->depth_format = format;
      break;
    }
  }
  if (impl->validation)
    if (auto errors = run_detail::validation_errors(*impl->validation); !errors.empty()) return errors;
  return impl;
}

void Renderer::set_timeout(std::chrono::nanoseconds timeout) { impl_->timeout = run_detail::clamp_timeout(timeout); }
std::chrono::nanoseconds Renderer::timeout() const { return impl_->timeout; }

const std::string& Renderer::device_name() const { return impl_->d->name; }
const DriverShaderCache& Renderer::driver_shader_cache() const { return impl_->d->shader_cache; }
bool Renderer::validating() const { return impl_->validation != nullptr; }
std::uint32_t Renderer::sub_texel_precision_bits() const { return impl_->d->limits.subTexelPrecisionBits; }

std::vector<std::string> Renderer::take_validation_warnings() {
  return impl_->validation ? impl_->validation->take_warnings() : std::vector<std::string>{};
}

Result<RenderedImage> Renderer::render(const RenderJob& job) {
  if (auto failed = run_detail::replace_if_broken(impl_)) return *failed;
  Impl& impl = *impl_;
  return run_detail::guarded<RenderedImage>(impl, "rendering",
                                            [&]() -> Result<RenderedImage> { return impl.render(job); });
}

Result<DeviceTiming> Renderer::time_draws(const RenderJob& job, int warmup, int repetitions) {
  if (auto failed = run_detail::replace_if_broken(impl_)) return *failed;
  Impl& impl = *impl_;
  return run_detail::guarded<DeviceTiming>(
      impl, "timing draws", [&]() -> Result<DeviceTiming> { return impl.time_draws(job, warmup, repetitions); });
}

Result<std::unique_ptr<ProbeRunner>> Renderer::probe_runner() {
  if (auto failed = run_detail::replace_if_broken(impl_)) return *failed;
  auto runner = ProbeRunner::open_on(impl_->d);
  if (runner) (*runner)->set_timeout(impl_->timeout);
  return runner;
}

}  // namespace phongc
