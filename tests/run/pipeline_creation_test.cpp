// The driver's compile as the run stage reports it (run/timing.h): each
// creation's two timed parts, whether its stages were new to the process,
// which pipeline cache it was given, and what the environment says of Mesa's
// disk cache when a device opens. Figures are only checked to be plausible:
// what they are is bench_compile's to measure.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "compile/compile.h"
#include "run/run.h"
#include "support/runner.h"
#include "support/test_probe.h"

namespace phongc {
namespace {

std::vector<std::uint32_t> compile_probe(const std::string& body) {
  auto spirv = compile_glsl(testing_support::test_probe(body, "local_size_x = 64", ""), ShaderStage::Compute);
  EXPECT_TRUE(spirv.ok()) << (spirv.ok() ? "" : format(spirv.errors()));
  return spirv.ok() ? *spirv : std::vector<std::uint32_t>{};
}

// Each test's own probe, so that no other test in the process has created it.
std::vector<std::uint32_t> probe_of(const std::string& test_name) {
  return compile_probe("  c = s.position.xyz; // " + test_name);
}

void expect_plausible(const PipelineCreation& creation) {
  EXPECT_GT(creation.seconds, 0);
  EXPECT_GE(creation.first_use_seconds, 0);
  EXPECT_LT(creation.total_seconds(), 60) << "a small probe";
  EXPECT_DOUBLE_EQ(creation.total_seconds(), creation.seconds + creation.first_use_seconds);
}

std::string errors_of(const auto& result) { return result.ok() ? std::string("(no error)") : format(result.errors()); }

TEST(PipelineCreation, EachRunStatesItsCreationFirstInTheProcessOnce) {
  const auto spirv = probe_of("EachRun");
  const std::vector<Sample> samples(3);
  auto first = test::runner().run_probe(spirv, samples);
  ASSERT_TRUE(first.ok()) << errors_of(first);
  EXPECT_EQ(first->colors.size(), 3u);
  ASSERT_TRUE(first->pipeline_creation.has_value());
  expect_plausible(*first->pipeline_creation);
  EXPECT_TRUE(first->pipeline_creation->first_in_process);
  EXPECT_FALSE(first->pipeline_creation->from_filled_cache);

  auto again = test::runner().run_probe(spirv, samples);
  ASSERT_TRUE(again.ok()) << errors_of(again);
  ASSERT_TRUE(again->pipeline_creation.has_value());
  EXPECT_FALSE(again->pipeline_creation->first_in_process) << "the same module, created again";
  EXPECT_EQ(again->colors, first->colors) << "the first-use dispatch wrote nothing the run reads";

  auto none = test::runner().run_probe(spirv, {});
  ASSERT_TRUE(none.ok()) << errors_of(none);
  EXPECT_FALSE(none->pipeline_creation.has_value()) << "no samples: no pipeline";
}

TEST(PipelineCreation, TimedRepeatsFromTheFilledCacheOrAnEmptyOne) {
  const auto spirv = probe_of("TimedRepeats");
  using Repeat = ProbeRunner::RepeatCache;
  auto filled = test::runner().time_pipeline_creations(spirv, 2, Repeat::Filled);
  ASSERT_TRUE(filled.ok()) << errors_of(filled);
  ASSERT_EQ(filled->size(), 3u);
  for (const PipelineCreation& c : *filled) expect_plausible(c);
  EXPECT_TRUE((*filled)[0].first_in_process);
  EXPECT_FALSE((*filled)[0].from_filled_cache);
  for (std::size_t i = 1; i < 3; ++i) {
    EXPECT_FALSE((*filled)[i].first_in_process);
    EXPECT_TRUE((*filled)[i].from_filled_cache);
  }
  auto empty = test::runner().time_pipeline_creations(spirv, 1, Repeat::Empty);
  ASSERT_TRUE(empty.ok()) << errors_of(empty);
  ASSERT_EQ(empty->size(), 2u);
  for (const PipelineCreation& c : *empty) {
    EXPECT_FALSE(c.first_in_process);
    EXPECT_FALSE(c.from_filled_cache);
  }

  EXPECT_FALSE(test::runner().time_pipeline_creations(spirv, -1, Repeat::Filled).ok());
  EXPECT_FALSE(test::runner().time_pipeline_creations({1, 2, 3}, 0, Repeat::Filled).ok()) << "not SPIR-V";
  EXPECT_TRUE(test::runner().run(spirv, std::vector<Sample>(2)).ok()) << "the runner is still usable";
}

TEST(PipelineCreation, TimedDispatchesStateTheirPipelinesCreation) {
  const auto spirv = probe_of("TimedDispatches");
  auto timing = test::runner().time_dispatches(spirv, std::vector<Sample>(64), {}, 0, 2);
  ASSERT_TRUE(timing.ok()) << errors_of(timing);
  expect_plausible(timing->pipeline_creation);
  EXPECT_TRUE(timing->pipeline_creation.first_in_process);
}

TEST(PipelineCreation, ColdOnlyFirstFromAnEmptyCacheWithTheDiskCacheOff) {
  const DriverShaderCache off{DriverShaderCache::Disk::Off, "test"};
  const DriverShaderCache on{DriverShaderCache::Disk::On, "test"};
  const DriverShaderCache unknown{DriverShaderCache::Disk::Unknown, "test"};
  PipelineCreation first;
  EXPECT_TRUE(cold(first, off));
  EXPECT_FALSE(cold(first, on));
  EXPECT_FALSE(cold(first, unknown));
  PipelineCreation again;
  again.first_in_process = false;
  EXPECT_FALSE(cold(again, off));
  PipelineCreation filled;
  filled.from_filled_cache = true;
  EXPECT_FALSE(cold(filled, off));
  EXPECT_STREQ(name(DriverShaderCache::Disk::Off), "off");
  EXPECT_STREQ(name(DriverShaderCache::Disk::On), "on");
  EXPECT_STREQ(name(DriverShaderCache::Disk::Unknown), "unknown");
}

// Sets the variables for the duration of a test and puts them back.
class Environment {
 public:
  void set(const char* name, const char* value) {
    const char* old = std::getenv(name);
    saved_.push_back({name, old ? std::optional<std::string>(old) : std::nullopt});
    value ? ::setenv(name, value, 1) : ::unsetenv(name);
  }
  ~Environment() {
    for (auto it = saved_.rbegin(); it != saved_.rend(); ++it)
      it->second ? ::setenv(it->first.c_str(), it->second->c_str(), 1) : ::unsetenv(it->first.c_str());
  }

 private:
  std::vector<std::pair<std::string, std::optional<std::string>>> saved_;
};

// What a device opened now says of its driver's disk cache.
DriverShaderCache cache_of_a_new_device() {
  auto opened = ProbeRunner::open();
  EXPECT_TRUE(opened.ok()) << errors_of(opened);
  return opened.ok() ? (*opened)->driver_shader_cache() : DriverShaderCache{};
}

TEST(PipelineCreation, MesasDiskCacheAsTheEnvironmentSetsIt) {
  const DriverShaderCache as_is = cache_of_a_new_device();
  if (as_is.disk == DriverShaderCache::Disk::Unknown) {
    EXPECT_NE(as_is.reason.find("caches of its own"), std::string::npos) << as_is.reason;
    GTEST_SKIP() << "not a Mesa driver: " << as_is.reason;
  }
  {
    Environment env;
    env.set("MESA_SHADER_CACHE_DISABLE", "YES");  // Mesa's booleans are any case.
    const DriverShaderCache off = cache_of_a_new_device();
    EXPECT_EQ(off.disk, DriverShaderCache::Disk::Off);
    EXPECT_EQ(off.reason, "MESA_SHADER_CACHE_DISABLE=YES");
  }
  {
    Environment env;
    env.set("MESA_SHADER_CACHE_DISABLE", "0");
    env.set("MESA_SHADER_CACHE_DIR", "/tmp/phongc-test-cache-dir");
    const DriverShaderCache on = cache_of_a_new_device();
    EXPECT_EQ(on.disk, DriverShaderCache::Disk::On);
    EXPECT_NE(on.reason.find("/tmp/phongc-test-cache-dir"), std::string::npos) << on.reason;
  }
  {
    Environment env;
    env.set("MESA_SHADER_CACHE_DISABLE", "sometimes");
    const DriverShaderCache on = cache_of_a_new_device();
    EXPECT_EQ(on.disk, DriverShaderCache::Disk::On) << "not a boolean: Mesa's default";
    EXPECT_NE(on.reason.find("not a boolean"), std::string::npos) << on.reason;
  }
  {
    Environment env;
    env.set("MESA_SHADER_CACHE_DISABLE", nullptr);
    env.set("MESA_GLSL_CACHE_DISABLE", "true");  // The older name, read where the newer is unset.
    EXPECT_EQ(cache_of_a_new_device().disk, DriverShaderCache::Disk::Off);
  }
  {
    Environment env;
    env.set("MESA_SHADER_CACHE_DISABLE", nullptr);
    env.set("MESA_GLSL_CACHE_DISABLE", nullptr);
    turn_driver_shader_caches_off();
    EXPECT_EQ(cache_of_a_new_device().disk, DriverShaderCache::Disk::Off);
  }
}

}  // namespace
}  // namespace phongc
