#pragma once
// Error metrics of shader output against the 113-bit oracle
// (reference/oracle.h): how far from the model itself, in the units a
// precision tier is judged by (relative error, ULPs of its format, 8-bit
// display codes). Unlike compare() this judges nothing; it measures.
#include <array>
#include <cstddef>
#include <vector>

#include "common/float_format.h"

namespace phongc {

struct ErrorMetrics {
  std::size_t samples = 0;  // Samples measured: all of them, the non-finite included.
  // Relative error |actual - oracle| / |oracle| over the channels with
  // |oracle| > 0. Percentiles are nearest-rank on those errors sorted
  // ascending: with n of them, the p-th percentile is the k-th smallest,
  // k = ceil(p n / 100) (k >= 1), computed in integers. So median_rel is the
  // ceil(n/2)-th (the lower middle when n is even) and p999_rel the
  // ceil(0.999 n)-th, the largest while n <= 1000; 0 when n is 0.
  double max_rel = 0, p999_rel = 0, median_rel = 0;
  // |actual - oracle| / ulp_of(oracle, format), over every channel (a zero
  // oracle included).
  double max_ulp = 0;
  // |clamp(actual, 0, 1) - clamp(oracle, 0, 1)| * 255: the error on an 8-bit
  // UNORM target, in units of its last bit.
  double max_lsb8 = 0;
  // Samples with a channel whose 8-bit code differs, code(x) =
  // round(clamp(x, 0, 1) * 255) with halves rounded away from zero (std::round),
  // by one code or more.
  std::size_t off_by_one_code = 0;
  // Samples with a NaN or Inf channel in actual or in oracle. They count in
  // `samples` and here only: no other metric includes any of their channels.
  std::size_t non_finite = 0;
};

// Throws std::invalid_argument when the two lists differ in length.
// Deterministic: the same inputs give the same metrics, bit for bit.
ErrorMetrics measure_errors(const std::vector<std::array<double, 3>>& actual,
                            const std::vector<std::array<double, 3>>& oracle, const FloatFormat& format);

// The spacing of the format's numbers in the binade of |x|: for
// 2^e <= |x| < 2^(e+1), ulp = 2^(e - p + 1) with p = 11, 24, 53 significant
// bits. At a power of two that is the spacing above it (ulp_of(1) = 2^-10,
// 2^-23, 2^-52), twice the spacing below. Below the smallest normal (2^-14,
// 2^-126, 2^-1022), 0 included, it is the smallest subnormal (2^-24, 2^-149,
// 2^-1074); above the largest finite number it stays that of the top binade
// (2^5 = 32, 2^104, 2^971). NaN for NaN or Inf.
double ulp_of(double x, const FloatFormat& format);

}  // namespace phongc
