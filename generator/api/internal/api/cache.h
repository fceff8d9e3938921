#pragma once
// The content-addressed cache of built shaders (phongc.hpp CacheSettings).
// An entry is one file, <key>.phongc, holding a magic line, the four
// outputs (SPIR-V, GLSL, reflection, values header) each as a 64-bit
// little-endian length and its bytes, and a 64-bit XXH3 checksum of all
// that precedes it. Every failure to read one is a miss; every failure to
// write one leaves the build as it was.
#include <phongc/phongc.hpp>

#include <mutex>
#include <optional>
#include <string>

#include "scene/scene.h"

namespace phongc::api {

// The key of `scene` built with `options`, or none when phongc cannot
// identify its own build (then nothing is cached: an entry could go stale).
std::optional<std::string> cache_key(const Scene& scene, const CompileOptions& options);

class ShaderCache {
 public:
  explicit ShaderCache(CacheSettings settings) : settings_(std::move(settings)) {}

  // The outputs stored under `key`; on a hit the entry counts as just used.
  std::optional<CompileResult> lookup(const std::string& key) const;
  // Stores a successful build's outputs, then evicts while over the limit.
  void store(const std::string& key, const CompileResult& result);

 private:
  void evict();
  CacheSettings settings_;
  std::mutex eviction_;  // One scan at a time in this process; other processes may scan too.
};

}  // namespace phongc::api
