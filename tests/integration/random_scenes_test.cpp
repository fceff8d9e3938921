// Randomised differential testing, a fixed-size run: random scenes in every
// tier build, validate, give finite output inside the propagated bound. The
// seed is printed; PHONGC_SEED=S reruns from S, and
// `build/bench/fuzz_scenes --seed S --count 1` reproduces one scene.
#include <gtest/gtest.h>

#include <cstdlib>

#include "pipeline/pipeline.h"
#include "support/random_scenes.h"
#include "support/runner.h"

namespace phongc {
namespace {

TEST(RandomScenes, EveryTierStaysFiniteAndInsideItsBound) {
  std::uint64_t first = 20261214;
  if (const char* env = std::getenv("PHONGC_SEED")) first = std::strtoull(env, nullptr, 10);
  std::printf("random scenes from seed %llu (PHONGC_SEED to change)\n", static_cast<unsigned long long>(first));
  constexpr int kScenes = 8;
  for (std::uint64_t seed = first; seed < first + kScenes; ++seed) {
    test::Random r(seed);
    const Scene scene = test::random_scene(r, seed, /*max_lights=*/8);
    const auto samples = test::random_samples(r, 64);
    for (auto tier : {Precision::Fp16, Precision::Fp32, Precision::Fp64}) {
      AnalysisOptions options;
      options.precision = tier;
      auto plan = analyse(scene, options);
      if (!plan) continue;  // Refused with a located diagnostic: allowed.
      auto v = verify(scene, *plan, samples, test::runner(), BuildOptions{});
      ASSERT_TRUE(v.ok()) << "seed " << seed << " " << name(tier) << ": " << format(v.errors());
      EXPECT_EQ(v->comparison.non_finite, 0u) << "seed " << seed << " " << name(tier);
      EXPECT_EQ(v->outside_bound, 0u) << "seed " << seed << " " << name(tier) << ": worst "
                                      << v->worst_bound_ratio << " of its bound";
    }
  }
}

}  // namespace
}  // namespace phongc
