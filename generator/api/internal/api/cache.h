#pragma once
// The content-addressed cache of built shaders (phongc.hpp CacheSettings).
// An entry is one file, <key>.phongc, holding a magic line, its own key and
// the four outputs (SPIR-V, GLSL, reflection, values header), each as a
// 64-bit little-endian length and its bytes, and a 64-bit XXH3 checksum of
// all that precedes it. Every failure to read one, and every entry that is
// not what a build for its key gives, is a miss; every failure to write one
// leaves the build as it was.
//
// The directory is opened once, without following a link, and used only if
// it is the user's own; every entry is then opened relative to it, never
// following a link and never blocking, so what lies in the directory cannot
// send a read elsewhere or stall it.
#include <phongc/phongc.hpp>

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace phongc::api {

// The key of `scene` built with `options`, or none when phongc cannot
// identify its own build (then nothing is cached: an entry could go stale).
std::optional<std::string> cache_key(const Scene& scene, const CompileOptions& options);

class ShaderCache {
 public:
  // Makes the directory when missing and checks it is the user's own; one
  // that is not (or cannot be opened) is noted once and never used.
  explicit ShaderCache(CacheSettings settings);
  ~ShaderCache();
  ShaderCache(const ShaderCache&) = delete;
  ShaderCache& operator=(const ShaderCache&) = delete;

  bool usable() const { return directory_ >= 0; }

  // The outputs stored under `key`, if they are what a build of `scene` (its
  // name, for the notes) with `options` gives; on a hit the entry counts as
  // just used. An entry refused is removed (the build stores a fresh one).
  std::optional<CompileResult> lookup(const std::string& key, const CompileOptions& options,
                                      std::string_view scene) const;
  // Stores a successful build's outputs, then scans: stale temporaries are
  // removed, and entries evicted while over the limit.
  void store(const std::string& key, const CompileResult& result);

  // What this cache has done since it was made (tests; --verbose says each).
  struct Statistics {
    std::uint64_t hits = 0;
    std::uint64_t misses = 0;   // Refused entries included.
    std::uint64_t refused = 0;  // Entries found but not handed out.
    std::uint64_t stale_temporaries_removed = 0;
    std::uint64_t evicted = 0;
  };
  Statistics statistics() const;

 private:
  void note(CacheNote::Kind kind, std::string text) const;
  void miss(std::string_view scene, const CompileOptions& options, const std::string& why) const;
  void scan();

  CacheSettings settings_;
  int directory_ = -1;   // The directory, opened once; -1: not used.
  std::mutex scanning_;  // One scan at a time in this process; other processes may scan too.
  mutable std::atomic<std::uint64_t> hits_{0}, misses_{0}, refused_{0};
  std::atomic<std::uint64_t> stale_temporaries_removed_{0}, evicted_{0};
};

}  // namespace phongc::api
