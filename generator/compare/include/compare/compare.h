#pragma once
// Stage 7, compare: shader output against the reference, with the tolerance
// written down next to the comparison (Amber's way), never implied.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace phongc {

// A sample's channel passes when |actual - expected| <= absolute[c] + relative * |expected|.
struct Tolerance {
  double relative = 0;
  std::array<double, 3> absolute{0, 0, 0};
};

struct Comparison {
  std::size_t samples = 0;
  std::size_t failures = 0;    // Samples with a channel out of tolerance or not finite.
  std::size_t non_finite = 0;  // Samples with a NaN or Inf channel.
  double max_abs_error = 0;
  // Over channels whose reference is non-zero; a zero reference is judged by
  // its absolute error alone.
  double max_rel_error = 0;
  std::size_t worst_sample = 0;  // The sample furthest outside (or least inside) its tolerance.
  double worst_ratio = 0;        // Its error / its tolerance: <= 1 passes.

  bool passed() const { return failures == 0; }
};

// `actual` is the shader's output as doubles: fp32 (and fp16) probes' floats
// widened exactly, fp64 probes' doubles as written.
Comparison compare(const std::vector<std::array<double, 3>>& actual, const std::vector<std::array<double, 3>>& expected,
                   const Tolerance& tolerance);

}  // namespace phongc
