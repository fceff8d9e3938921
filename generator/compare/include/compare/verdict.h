#pragma once
// The one summary of a check against the propagated error bound (bound/):
// what the probe's and the render's verifications carry, and what `check`'s
// figures and the benchmarks' verdict cells show. judge() is the one rule
// that fills it, for a sample of the probe and for a pixel alike.
#include <array>
#include <cstddef>

namespace phongc {

// One channel's error as a fraction of its bound: 0 when both are 0, +inf
// for an error (or a NaN) where the bound allows none.
double bound_ratio(double error, double bound);

struct BoundVerdict {
  std::size_t checked = 0;        // Samples or pixels.
  std::size_t outside_bound = 0;  // Of them, with a channel whose error exceeds its bound, or is NaN.
  // The largest error / bound over every channel whose bound is above 0 (one
  // that errs with a bound of 0 is counted outside, and would make this
  // +inf, saying nothing of the others).
  double worst_bound_ratio = 0;
  double largest_bound = 0;  // The largest per-channel bound: the scene's bound over what was checked.
  double max_abs_error = 0;
  double max_rel_error = 0;  // Over channels whose reference is not 0.

  bool passed() const { return outside_bound == 0; }
};

// Judges one sample or pixel, `color` against `reference` within `bound`
// channel by channel, into `verdict`; returns its channels' largest
// bound_ratio.
double judge(const std::array<double, 3>& color, const std::array<double, 3>& reference,
             const std::array<double, 3>& bound, BoundVerdict& verdict);

}  // namespace phongc
