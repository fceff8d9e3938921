#pragma once
// How long device work took: the probe's dispatches (run.h), the renderer's
// draws (render.h), and the driver's compile of the pipelines both create.
#include <optional>
#include <string>
#include <vector>

namespace phongc {

// One pipeline creation: the driver's compile of every stage, in two parts,
// each timed with the host's steady clock. A driver may compile in either:
// lavapipe's vkCreate*Pipelines only translates SPIR-V to NIR and optimises
// it, and LLVM generates the machine code at the pipeline's first dispatch
// or draw, every time (docs/performance.md).
struct PipelineCreation {
  // The one vkCreateComputePipelines or vkCreateGraphicsPipelines call (the
  // shader modules are made before the clock starts).
  double seconds = 0;
  // The first submission with the pipeline, made right after it with next
  // to no work of its own, submitted and waited for: for the probe a
  // dispatch of no samples (one workgroup that returns at once), for the
  // renderer one triangle of the mesh (and the texture's upload).
  double first_use_seconds = 0;
  // No pipeline of the same stages (their SPIR-V and entry points) had been
  // created in this process before, on any device.
  bool first_in_process = true;
  // Given the VkPipelineCache an earlier creation of the same stages filled
  // (ProbeRunner::time_pipeline_creations' repeats); otherwise a new, empty
  // one, so no application-level cache can answer it.
  bool from_filled_cache = false;

  // The driver's compile, wherever it happened.
  double total_seconds() const { return seconds + first_use_seconds; }
};

// Whether the driver may answer a pipeline creation from a cache of its own
// on disk, which outlives the process: then even a first creation in a fresh
// process may only look its compile up. What the environment says, read when
// the device opened.
struct DriverShaderCache {
  enum class Disk {
    Off,      // Mesa, told not to (MESA_SHADER_CACHE_DISABLE).
    On,       // Mesa, as by default.
    Unknown,  // Another driver: it keeps its own caches, which phongc cannot see.
  };
  Disk disk = Disk::Unknown;
  // Why, for a reader: "MESA_SHADER_CACHE_DISABLE=true", "Mesa's default
  // (MESA_SHADER_CACHE_DISABLE unset; in $XDG_CACHE_HOME/mesa_shader_cache)",
  // "NVIDIA keeps its own shader cache, which phongc cannot see".
  std::string reason;
};

// "off", "on" or "unknown".
const char* name(DriverShaderCache::Disk disk);

// A creation that compiled from scratch: the first of its stages in the
// process, from an empty VkPipelineCache, with the driver's disk cache off.
// Anything else may have been looked up instead (or, where the driver keeps
// no such cache, compiled again: the figures say which).
inline bool cold(const PipelineCreation& creation, const DriverShaderCache& cache) {
  return creation.first_in_process && !creation.from_filled_cache && cache.disk == DriverShaderCache::Disk::Off;
}

// For benchmarks and timing tests, before the first device opens (Mesa
// reads it then): sets MESA_SHADER_CACHE_DISABLE=true in this process's
// environment, so that on Mesa's drivers every first creation compiles.
// Other drivers keep caches of their own, with switches of their own, which
// this leaves alone. Not thread-safe (setenv): call it from main().
void turn_driver_shader_caches_off();

// turn_driver_shader_caches_off for as long as it lives, then the variable
// as it was: for a device opened with the cache off beside others opened as
// the environment says. As unsafe with other threads.
class DriverShaderCachesOff {
 public:
  DriverShaderCachesOff();
  ~DriverShaderCachesOff();
  DriverShaderCachesOff(const DriverShaderCachesOff&) = delete;
  DriverShaderCachesOff& operator=(const DriverShaderCachesOff&) = delete;

 private:
  std::optional<std::string> saved_;  // Unset when empty.
};

struct DeviceTiming {
  std::vector<double> seconds;  // One per timed repetition, in order.
  std::string clock;            // "gpu timestamps" or "host wall clock".
  // The pipeline the repetitions ran, created once before them.
  PipelineCreation pipeline_creation;
};

}  // namespace phongc
