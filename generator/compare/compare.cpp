#include "compare/compare.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phongc {

Comparison compare(const std::vector<std::array<double, 3>>& actual, const std::vector<std::array<double, 3>>& expected,
                   const Tolerance& tolerance) {
  Comparison result;
  result.samples = std::min(actual.size(), expected.size());
  // A length mismatch is a failure of every missing sample.
  result.failures = std::max(actual.size(), expected.size()) - result.samples;
  for (std::size_t i = 0; i < result.samples; ++i) {
    bool failed = false;
    double ratio = 0;
    for (int c = 0; c < 3; ++c) {
      const double a = actual[i][c], e = expected[i][c];
      if (!std::isfinite(a)) {
        failed = true;
        ratio = std::numeric_limits<double>::infinity();
        continue;
      }
      const double error = std::abs(a - e);
      result.max_abs_error = std::max(result.max_abs_error, error);
      if (e != 0) result.max_rel_error = std::max(result.max_rel_error, error / std::abs(e));
      const double allowed = tolerance.absolute[c] + tolerance.relative * std::abs(e);
      const double r = allowed > 0 ? error / allowed : (error > 0 ? std::numeric_limits<double>::infinity() : 0);
      ratio = std::max(ratio, r);
      if (error > allowed) failed = true;
    }
    bool non_finite = !std::isfinite(actual[i][0]) || !std::isfinite(actual[i][1]) || !std::isfinite(actual[i][2]);
    if (non_finite) ++result.non_finite;
    if (failed) ++result.failures;
    if (ratio > result.worst_ratio || i == 0) {
      result.worst_ratio = ratio;
      result.worst_sample = i;
    }
  }
  return result;
}

}  // namespace phongc
