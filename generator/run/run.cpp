#include "run/run.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vulkan/vulkan_raii.hpp>

#include "common/probe_abi.h"
#include "run/device.h"
#include "run/memory.h"
#include "run/spirv_check.h"
#include "run/timestamps.h"
#include "run/validation.h"
#include "run/vulkan_call.h"

namespace phongc {
namespace {

using probe_abi::ColorFormat;
using probe_abi::kWorkgroupSize;
using probe_abi::PushConstants;
using probe_abi::SampleRecord;
using run_detail::create_host_buffer;
using run_detail::HostBuffer;
using run_detail::vk_call;

// The colours buffer is filled with this before each dispatch, so a probe that
// skips samples is reported instead of returning the previous run's colours.
// A quiet NaN with a payload no arithmetic produces: one per component, of the
// format's width (ColorFormat::Float32, ColorFormat::Float64).
constexpr std::uint32_t kUnwrittenBits = 0x7fc0dead;
constexpr std::uint64_t kUnwrittenBits64 = 0x7ff800000000deadull;

// The buffer limits that bound the samples of one dispatch are those of the
// samples buffer: a colours element is never larger than a SampleRecord.
static_assert(sizeof(SampleRecord) >= probe_abi::color_element_bytes(ColorFormat::Float64));

// Bytes of the zero-filled uniform buffer bound at kValuesBinding before any
// values are uploaded (every device takes at least 16384).
constexpr vk::DeviceSize kMinValuesBytes = 256;

// A pipeline built for one probe, with its inputs uploaded: what one or more
// dispatches need.
struct PreparedProbe {
  vk::raii::Pipeline pipeline{nullptr};
  PipelineCreation creation;
  std::uint32_t count = 0;
};

// The compute pipeline of `spirv`, its module made and destroyed with it
// (a pipeline does not need its module once created). Takes its inputs by
// value: it runs on create_pipeline_within's thread.
run_detail::CreatePipeline compute_pipeline(std::vector<std::uint32_t> spirv, std::string entry_point,
                                            vk::PipelineLayout layout) {
  return [spirv = std::move(spirv), entry_point = std::move(entry_point), layout](
             const vk::raii::Device& device, const vk::raii::PipelineCache& cache) {
    const vk::raii::ShaderModule module = vk_call(
        "vkCreateShaderModule", [&] { return vk::raii::ShaderModule(device, vk::ShaderModuleCreateInfo({}, spirv)); });
    const vk::PipelineShaderStageCreateInfo stage({}, vk::ShaderStageFlagBits::eCompute, *module, entry_point.c_str());
    const vk::ComputePipelineCreateInfo info({}, stage, layout);
    return run_detail::time_creation("vkCreateComputePipelines",
                                     [&] { return vk::raii::Pipeline(device, cache, info); });
  };
}

}  // namespace

// The device comes first, so C++ destroys it last: everything below is made
// from it (sets and buffers before the device, as Vulkan needs). Once the
// device is broken the whole Impl is abandoned, never destroyed
// (run_detail::retire).
struct ProbeRunner::Impl {
  std::shared_ptr<run_detail::Device> d;  // Shared with a Renderer's (Renderer::probe_runner).
  // Read by run_detail::guarded(); they live in the device.
  run_detail::ValidationLog* validation = nullptr;
  std::optional<std::string>& broken;
  // The longest a pipeline creation or a dispatch may take (set_timeout).
  std::chrono::nanoseconds timeout = kDefaultDeviceTimeout;

  // Around the dispatch (unavailable where the queue has no timestamps).
  std::optional<run_detail::Timestamps> timestamps;
  vk::raii::DescriptorSetLayout set_layout{nullptr};
  vk::raii::PipelineLayout pipeline_layout{nullptr};
  vk::raii::DescriptorPool descriptor_pool{nullptr};
  vk::raii::DescriptorSet descriptor_set{nullptr};

  // Grown on demand: `capacity` samples fit in both, the colours at
  // `color_element` bytes each (the widest ColorFormat run so far).
  HostBuffer samples_buffer;
  HostBuffer colors_buffer;
  std::uint32_t capacity = 0;
  vk::DeviceSize color_element = 0;
  // The std140 run-time values at kValuesBinding, `values_capacity` bytes;
  // always bound, zero past the values last uploaded.
  HostBuffer values_buffer;
  vk::DeviceSize values_capacity = 0;

  // The pipeline of a dispatch that timed out: still in use by the device, so
  // it is abandoned with the Impl.
  std::vector<vk::raii::Pipeline> in_flight_pipelines;

  explicit Impl(std::shared_ptr<run_detail::Device> device)
      : d(std::move(device)), validation(d->validation.get()), broken(d->broken) {}
  // Nothing may be destroyed while the device still uses it.
  ~Impl() { d->wait_idle(); }

  // The probe's objects on `device`.
  static Result<std::unique_ptr<Impl>> open(std::shared_ptr<run_detail::Device> device);

  // The timestamp query pool and the ABI's layouts, set and values buffer.
  void create_probe_objects();
  void ensure_capacity(std::uint32_t count, ColorFormat format);
  void upload_values(const std::vector<std::byte>& values);
  // Checks what a dispatch of `spirv` over `samples` with `values` needs.
  Result<run_detail::ProbeShader> check(const std::vector<std::uint32_t>& spirv, const std::vector<Sample>& samples,
                                        const std::vector<std::byte>& values, ColorFormat format) const;
  // Uploads samples and values and builds the pipeline; with `preset_colors`
  // the colours are set to "unwritten" first, for a read-back to check.
  PreparedProbe prepare(const std::vector<std::uint32_t>& spirv, const run_detail::ProbeShader& shader,
                        const std::vector<Sample>& samples, const std::vector<std::byte>& values, ColorFormat format,
                        bool preset_colors);
  // Creates the probe's compute pipeline with `cache` (a new, empty one when null).
  run_detail::CreatedPipeline create_pipeline(const std::vector<std::uint32_t>& spirv,
                                              const run_detail::ProbeShader& shader,
                                              run_detail::SharedPipelineCache cache = nullptr);
  // Records, submits and waits for one dispatch of `count` samples with
  // `pipeline` (at least one workgroup, so even an empty dispatch runs it),
  // between timestamps with `gpu_timed`. Returns the host's time from submit
  // to the end of the wait. Past the timeout the pipeline is kept alive, the
  // device marked broken with a message naming `what`, which is thrown.
  double submit_dispatch(vk::raii::Pipeline& pipeline, std::uint32_t count, bool gpu_timed, const char* what);
  // The empty dispatch right after a creation (PipelineCreation::first_use_seconds).
  double first_use(vk::raii::Pipeline& pipeline);
  // Records, submits and waits for one dispatch of all of `probe`'s samples.
  // With `timed`, returns how long it took: from timestamps where the queue
  // has them, otherwise host time around submit and wait.
  std::optional<double> dispatch(PreparedProbe& probe, bool timed);
  std::vector<std::array<double, 3>> read_colors(std::uint32_t count, ColorFormat format) const;
};

void ProbeRunner::Impl::create_probe_objects() {
  const vk::raii::Device& device = d->device;
  timestamps.emplace(*d);
  // The layouts are the ABI, so they do not depend on the shader.
  const std::array<vk::DescriptorSetLayoutBinding, 3> bindings{{
      {probe_abi::kSamplesBinding, vk::DescriptorType::eStorageBuffer, 1, vk::ShaderStageFlagBits::eCompute},
      {probe_abi::kColorsBinding, vk::DescriptorType::eStorageBuffer, 1, vk::ShaderStageFlagBits::eCompute},
      {probe_abi::kValuesBinding, vk::DescriptorType::eUniformBuffer, 1, vk::ShaderStageFlagBits::eCompute},
  }};
  set_layout = vk_call("vkCreateDescriptorSetLayout", [&] {
    return vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, bindings));
  });
  const vk::PushConstantRange push_range(vk::ShaderStageFlagBits::eCompute, 0, sizeof(PushConstants));
  pipeline_layout = vk_call("vkCreatePipelineLayout", [&] {
    return vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, *set_layout, push_range));
  });
  const std::array<vk::DescriptorPoolSize, 2> pool_sizes{{
      {vk::DescriptorType::eStorageBuffer, 2},
      {vk::DescriptorType::eUniformBuffer, 1},
  }};
  descriptor_pool = vk_call("vkCreateDescriptorPool", [&] {
    // FreeDescriptorSet: the RAII set frees itself.
    return vk::raii::DescriptorPool(
        device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, pool_sizes));
  });
  descriptor_set = vk_call("vkAllocateDescriptorSets", [&] {
    vk::raii::DescriptorSets sets(device, vk::DescriptorSetAllocateInfo(*descriptor_pool, *set_layout));
    return std::move(sets.front());
  });
  upload_values({});  // Binding 2 is valid from the start.
}

// Called only when no dispatch is pending (the previous run waited on its
// fence), so the old buffers and the descriptor set may be replaced.
void ProbeRunner::Impl::ensure_capacity(std::uint32_t count, ColorFormat format) {
  // Colours stay as wide as the widest format so far, so alternating formats
  // do not reallocate back and forth.
  const vk::DeviceSize element = std::max<vk::DeviceSize>(color_element, probe_abi::color_element_bytes(format));
  const bool grow_samples = count > capacity;
  if (!grow_samples && element == color_element) return;
  std::uint32_t new_capacity = capacity;
  if (grow_samples) {
    // Grow geometrically so a rising series of runs does not reallocate each
    // time, but never past what one dispatch can address.
    const std::uint64_t limit = std::min<std::uint64_t>(
        {std::uint64_t{kWorkgroupSize} * d->limits.maxComputeWorkGroupCount[0],
         d->limits.maxStorageBufferRange / sizeof(SampleRecord), std::numeric_limits<std::uint32_t>::max()});
    const auto grown = static_cast<std::uint32_t>(
        std::max<std::uint64_t>(count, std::min<std::uint64_t>(std::uint64_t{capacity} * 2, limit)));
    new_capacity = std::max<std::uint32_t>(grown, 1024);
  }

  // Build both before replacing either, so a failed allocation leaves the old pair intact.
  constexpr auto kStorage = vk::BufferUsageFlagBits::eStorageBuffer;
  HostBuffer new_samples;
  if (grow_samples) {
    new_samples = create_host_buffer(d->device, d->memory_properties,
                                     vk::DeviceSize{new_capacity} * sizeof(SampleRecord), kStorage);
  }
  HostBuffer new_colors =
      create_host_buffer(d->device, d->memory_properties, vk::DeviceSize{new_capacity} * element, kStorage,
                         vk::MemoryPropertyFlagBits::eHostCached);  // Read back by the host.

  const vk::DescriptorBufferInfo samples_info(grow_samples ? *new_samples.buffer : *samples_buffer.buffer, 0,
                                              VK_WHOLE_SIZE);
  const vk::DescriptorBufferInfo colors_info(*new_colors.buffer, 0, VK_WHOLE_SIZE);
  const std::array<vk::WriteDescriptorSet, 2> writes{{
      {*descriptor_set, probe_abi::kSamplesBinding, 0, vk::DescriptorType::eStorageBuffer, nullptr, samples_info},
      {*descriptor_set, probe_abi::kColorsBinding, 0, vk::DescriptorType::eStorageBuffer, nullptr, colors_info},
  }};
  d->device.updateDescriptorSets(writes, nullptr);

  if (grow_samples) samples_buffer = std::move(new_samples);
  colors_buffer = std::move(new_colors);
  capacity = new_capacity;
  color_element = element;
}

// Called only when no dispatch is pending. Binds `values` at kValuesBinding
// with a range of its size rounded up to 16 (std140 blocks are); empty values
// bind the whole zero-filled buffer. Everything past the values is zeroed, so
// a block larger than its values reads zeros, never an earlier scene's values.
void ProbeRunner::Impl::upload_values(const std::vector<std::byte>& values) {
  const vk::DeviceSize max_range = d->limits.maxUniformBufferRange;  // Checked against values.size() by the caller.
  const vk::DeviceSize range = std::min<vk::DeviceSize>((values.size() + 15) / 16 * 16, max_range);
  if (range > values_capacity || !*values_buffer.buffer) {
    const vk::DeviceSize grown = std::max({range, kMinValuesBytes, std::min(values_capacity * 2, max_range)});
    values_buffer = create_host_buffer(d->device, d->memory_properties, grown, vk::BufferUsageFlagBits::eUniformBuffer);
    values_capacity = grown;
  }
  auto* bytes = static_cast<std::byte*>(values_buffer.mapped);
  if (!values.empty()) std::memcpy(bytes, values.data(), values.size());
  std::fill(bytes + values.size(), bytes + values_capacity, std::byte{0});

  const vk::DescriptorBufferInfo values_info(*values_buffer.buffer, 0, values.empty() ? values_capacity : range);
  const vk::WriteDescriptorSet write(*descriptor_set, probe_abi::kValuesBinding, 0, vk::DescriptorType::eUniformBuffer,
                                     nullptr, values_info);
  d->device.updateDescriptorSets(write, nullptr);
}

Result<run_detail::ProbeShader> ProbeRunner::Impl::check(const std::vector<std::uint32_t>& spirv,
                                                         const std::vector<Sample>& samples,
                                                         const std::vector<std::byte>& values,
                                                         ColorFormat format) const {
  auto shader = run_detail::check_probe_spirv(spirv, d->shader_support, format);
  if (!shader) return shader.errors();

  const vk::PhysicalDeviceLimits& limits = d->limits;
  if (values.size() > limits.maxUniformBufferRange) {
    return make<diag::DeviceLimit>(fmt::format(
        "{} bytes of run-time values do not fit the uniform buffer at binding {} on \"{}\": maxUniformBufferRange is "
        "{} bytes",
        values.size(), probe_abi::kValuesBinding, d->name, limits.maxUniformBufferRange));
  }
  const std::uint64_t max_groups = limits.maxComputeWorkGroupCount[0];
  const std::uint64_t max_samples =
      std::min<std::uint64_t>({max_groups * kWorkgroupSize, limits.maxStorageBufferRange / sizeof(SampleRecord),
                               std::numeric_limits<std::uint32_t>::max()});
  if (samples.size() > max_samples) {
    return make<diag::DeviceLimit>(fmt::format(
        "{} samples do not fit one probe dispatch on \"{}\": it takes at most {} (maxComputeWorkGroupCount[0] = {} "
        "workgroups of {}; maxStorageBufferRange = {} bytes of {}-byte SampleRecords); split the sample set",
        samples.size(), d->name, max_samples, max_groups, kWorkgroupSize, limits.maxStorageBufferRange,
        sizeof(SampleRecord)));
  }
  return shader;
}

PreparedProbe ProbeRunner::Impl::prepare(const std::vector<std::uint32_t>& spirv, const run_detail::ProbeShader& shader,
                                         const std::vector<Sample>& samples, const std::vector<std::byte>& values,
                                         ColorFormat format, bool preset_colors) {
  const auto count = static_cast<std::uint32_t>(samples.size());  // Range checked by check().
  ensure_capacity(count, format);
  upload_values(values);

  // Upload: one SampleRecord per sample, w = 0.
  auto* records = static_cast<unsigned char*>(samples_buffer.mapped);
  for (std::uint32_t i = 0; i < count; ++i) {
    const Sample& s = samples[i];
    const SampleRecord record{{s.position[0], s.position[1], s.position[2], 0.0f},
                              {s.normal[0], s.normal[1], s.normal[2], 0.0f},
                              {s.color[0], s.color[1], s.color[2], 0.0f}};
    std::memcpy(records + std::size_t{i} * sizeof(SampleRecord), &record, sizeof record);
  }
  if (preset_colors && format == ColorFormat::Float64) {
    auto* colors = static_cast<std::uint64_t*>(colors_buffer.mapped);
    std::fill(colors, colors + std::size_t{count} * 4, kUnwrittenBits64);
  } else if (preset_colors) {
    auto* colors = static_cast<std::uint32_t*>(colors_buffer.mapped);
    std::fill(colors, colors + std::size_t{count} * 4, kUnwrittenBits);
  }

  // The pipeline is per shader; everything it binds to is cached.
  PreparedProbe probe;
  probe.count = count;
  auto created = create_pipeline(spirv, shader);
  probe.pipeline = std::move(created.pipeline);
  probe.creation = created.creation;
  return probe;
}

run_detail::CreatedPipeline ProbeRunner::Impl::create_pipeline(const std::vector<std::uint32_t>& spirv,
                                                               const run_detail::ProbeShader& shader,
                                                               run_detail::SharedPipelineCache cache) {
  const std::size_t key = run_detail::stages_key({{&spirv, &shader.entry_point}});
  auto created = run_detail::create_pipeline_within(d, timeout, "creating the probe's compute pipeline", key,
                                                    compute_pipeline(spirv, shader.entry_point, *pipeline_layout),
                                                    std::move(cache));
  created.creation.first_use_seconds = first_use(created.pipeline);
  return created;
}

double ProbeRunner::Impl::submit_dispatch(vk::raii::Pipeline& pipeline, std::uint32_t count, bool gpu_timed,
                                          const char* what) {
  d->begin_commands();
  vk::raii::CommandBuffer& commands = d->command_buffer;
  if (gpu_timed) timestamps->record_start(commands);
  commands.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline);
  commands.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *pipeline_layout, 0, *descriptor_set, nullptr);
  const PushConstants push{count};
  commands.pushConstants<PushConstants>(*pipeline_layout, vk::ShaderStageFlagBits::eCompute, 0, push);
  commands.dispatch(std::max<std::uint32_t>(1, (count + kWorkgroupSize - 1) / kWorkgroupSize), 1, 1);
  if (gpu_timed) timestamps->record_end(commands);
  // Shader writes must be visible to the host read that may follow. (Host
  // writes before the submission are made visible to the device by it.)
  const vk::MemoryBarrier to_host(vk::AccessFlagBits::eShaderWrite, vk::AccessFlagBits::eHostRead);
  commands.pipelineBarrier(vk::PipelineStageFlagBits::eComputeShader, vk::PipelineStageFlagBits::eHost, {}, to_host,
                           nullptr, nullptr);

  const auto waited = d->submit_and_wait(timeout);
  if (waited.result != vk::Result::eSuccess) {
    // Still running: keep what it uses alive and stop using this device.
    in_flight_pipelines.push_back(std::move(pipeline));
    broken = fmt::format("{} {} ({})", what, run_detail::not_finished(*d, timeout), vk::to_string(waited.result));
    throw std::runtime_error(*broken);
  }
  return waited.host.count();
}

double ProbeRunner::Impl::first_use(vk::raii::Pipeline& pipeline) {
  return submit_dispatch(pipeline, 0, /*gpu_timed=*/false,
                         "the probe's first dispatch (empty: where a driver may compile at first use)");
}

std::optional<double> ProbeRunner::Impl::dispatch(PreparedProbe& probe, bool timed) {
  const bool gpu_timed = timed && timestamps->available();
  const double host = submit_dispatch(probe.pipeline, probe.count, gpu_timed, "a probe dispatch");
  if (!timed) return std::nullopt;
  if (!gpu_timed) return host;
  return timestamps->seconds();
}

namespace {

// Reads `count` colours of `Word` components (uint32_t for Float32, uint64_t
// for Float64; `Value` the matching float type) and widens them to double,
// exactly. Returns how many were still all `unwritten`, and the first.
template <class Word, class Value>
std::pair<std::uint32_t, std::uint32_t> widen_colors(const void* mapped, Word unwritten,
                                                     std::vector<std::array<double, 3>>& result) {
  static_assert(sizeof(Word) == sizeof(Value));
  const auto* words = static_cast<const Word*>(mapped);
  std::uint32_t skipped = 0;
  std::uint32_t first = 0;
  for (std::size_t i = 0; i < result.size(); ++i) {
    std::array<Word, 4> bits{};
    std::memcpy(bits.data(), words + i * 4, sizeof bits);
    if (std::all_of(bits.begin(), bits.end(), [unwritten](Word w) { return w == unwritten; })) {
      if (skipped++ == 0) first = static_cast<std::uint32_t>(i);
    }
    for (int c = 0; c < 3; ++c) {
      Value value;
      std::memcpy(&value, &bits[c], sizeof value);
      result[i][c] = static_cast<double>(value);
    }
  }
  return {skipped, first};
}

}  // namespace

std::vector<std::array<double, 3>> ProbeRunner::Impl::read_colors(std::uint32_t count, ColorFormat format) const {
  std::vector<std::array<double, 3>> result(count);
  const auto [unwritten, first_unwritten] =
      format == ColorFormat::Float64
          ? widen_colors<std::uint64_t, double>(colors_buffer.mapped, kUnwrittenBits64, result)
          : widen_colors<std::uint32_t, float>(colors_buffer.mapped, kUnwrittenBits, result);
  if (unwritten != 0) {
    throw std::runtime_error(
        fmt::format("the probe wrote no colour for {} of {} samples (first: sample {}); it must write colors[i] for "
                    "every i < count",
                    unwritten, count, first_unwritten));
  }
  return result;
}

ProbeRunner::ProbeRunner(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ProbeRunner::~ProbeRunner() { run_detail::retire(impl_); }

const std::string& ProbeRunner::device_name() const { return impl_->d->name; }

Result<std::unique_ptr<ProbeRunner>> ProbeRunner::open(const std::string& device_filter,
                                                       std::optional<bool> validation) {
  auto device = run_detail::open_device(device_filter, validation, run_detail::QueueUse::Compute);
  if (!device) return device.errors();
  return open_on(std::move(*device));
}

Result<std::unique_ptr<ProbeRunner::Impl>> ProbeRunner::Impl::open(std::shared_ptr<run_detail::Device> device) {
  auto impl = std::make_unique<Impl>(std::move(device));
  try {
    impl->create_probe_objects();
  } catch (const std::exception& e) {
    return make<diag::NoDevice>(e.what());
  }
  if (impl->validation)
    if (auto errors = run_detail::validation_errors(*impl->validation); !errors.empty()) return errors;
  return impl;
}

Result<std::unique_ptr<ProbeRunner>> ProbeRunner::open_on(std::shared_ptr<run_detail::Device> device) {
  auto impl = Impl::open(std::move(device));
  if (!impl) return impl.errors();
  return std::unique_ptr<ProbeRunner>(new ProbeRunner(std::move(*impl)));
}

void ProbeRunner::set_timeout(std::chrono::nanoseconds timeout) { impl_->timeout = run_detail::clamp_timeout(timeout); }
std::chrono::nanoseconds ProbeRunner::timeout() const { return impl_->timeout; }

bool device_work_abandoned() { return run_detail::abandoned_any(); }

void quick_exit_if_abandoned(int status) {
  if (!device_work_abandoned()) return;
  std::fflush(nullptr);
  std::_Exit(status);
}

bool ProbeRunner::validating() const { return impl_->validation != nullptr; }

std::vector<std::string> ProbeRunner::take_validation_warnings() {
  return impl_->validation ? impl_->validation->take_warnings() : std::vector<std::string>{};
}

const DriverShaderCache& ProbeRunner::driver_shader_cache() const { return impl_->d->shader_cache; }

Result<std::vector<std::array<double, 3>>> ProbeRunner::run(const std::vector<std::uint32_t>& spirv,
                                                            const std::vector<Sample>& samples,
                                                            const std::vector<std::byte>& values, ColorFormat format) {
  auto probe_run = run_probe(spirv, samples, values, format);
  if (!probe_run) return probe_run.errors();
  return std::move(probe_run->colors);
}

Result<ProbeRun> ProbeRunner::run_probe(const std::vector<std::uint32_t>& spirv, const std::vector<Sample>& samples,
                                        const std::vector<std::byte>& values, ColorFormat format) {
  if (auto failed = run_detail::replace_if_broken(impl_)) return *failed;
  Impl& impl = *impl_;
  return run_detail::guarded<ProbeRun>(impl, "running the probe", [&]() -> Result<ProbeRun> {
    auto shader = impl.check(spirv, samples, values, format);
    if (!shader) return shader.errors();
    if (samples.empty()) return ProbeRun{};
    PreparedProbe probe = impl.prepare(spirv, *shader, samples, values, format, /*preset_colors=*/true);
    impl.dispatch(probe, /*timed=*/false);
    return ProbeRun{impl.read_colors(probe.count, format), probe.creation};
  });
}

Result<std::vector<PipelineCreation>> ProbeRunner::time_pipeline_creations(const std::vector<std::uint32_t>& spirv,
                                                                           int repeats, RepeatCache repeat_cache,
                                                                           ColorFormat format) {
  if (auto failed = run_detail::replace_if_broken(impl_)) return *failed;
  Impl& impl = *impl_;
  using Creations = std::vector<PipelineCreation>;
  return run_detail::guarded<Creations>(impl, "timing pipeline creation", [&]() -> Result<Creations> {
    if (repeats < 0) {
      return make<diag::Misuse>(fmt::format("time_pipeline_creations needs repeats >= 0, got {}", repeats));
    }
    auto shader = impl.check(spirv, {}, {}, format);
    if (!shader) return shader.errors();
    impl.ensure_capacity(1, format);  // The first-use dispatch binds both buffers.
    const run_detail::SharedPipelineCache first_cache = run_detail::new_pipeline_cache(*impl.d);
    Creations creations;
    for (int i = 0; i <= repeats; ++i) {
      const bool reuse = i > 0 && repeat_cache == RepeatCache::Filled;
      PipelineCreation creation =
          impl.create_pipeline(spirv, *shader, i == 0 || reuse ? first_cache : nullptr).creation;
      creation.from_filled_cache = reuse;
      creations.push_back(creation);
    }
    return creations;
  });
}

Result<ProbeRunner::DispatchTiming> ProbeRunner::time_dispatches(const std::vector<std::uint32_t>& spirv,
                                                                 const std::vector<Sample>& samples,
                                                                 const std::vector<std::byte>& values, int warmup,
                                                                 int repetitions, ColorFormat format) {
  if (auto failed = run_detail::replace_if_broken(impl_)) return *failed;
  Impl& impl = *impl_;
  return run_detail::guarded<DispatchTiming>(impl, "timing the probe", [&]() -> Result<DispatchTiming> {
    if (repetitions <= 0) {
      return make<diag::Misuse>(
          fmt::format("time_dispatches needs at least one timed repetition, got {}", repetitions));
    }
    if (warmup < 0) return make<diag::Misuse>(fmt::format("time_dispatches needs warmup >= 0, got {}", warmup));
    if (samples.empty()) return make<diag::Misuse>("time_dispatches needs at least one sample to dispatch");
    auto shader = impl.check(spirv, samples, values, format);
    if (!shader) return shader.errors();

    PreparedProbe probe = impl.prepare(spirv, *shader, samples, values, format, /*preset_colors=*/false);
    for (int i = 0; i < warmup; ++i) impl.dispatch(probe, /*timed=*/false);
    DispatchTiming timing;
    timing.clock = impl.timestamps->available() ? "gpu timestamps" : "host wall clock";
    timing.pipeline_creation = probe.creation;
    timing.seconds.reserve(static_cast<std::size_t>(repetitions));
    for (int i = 0; i < repetitions; ++i) timing.seconds.push_back(*impl.dispatch(probe, /*timed=*/true));
    return timing;
  });
}

}  // namespace phongc
