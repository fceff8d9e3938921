#include "compare/verdict.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phongc {

double bound_ratio(double error, double bound) {
  if (std::isnan(error) || std::isnan(bound)) return std::numeric_limits<double>::infinity();
  if (error == 0) return 0;
  if (bound == 0) return std::numeric_limits<double>::infinity();
  return error / bound;
}

double judge(const std::array<double, 3>& color, const std::array<double, 3>& reference,
             const std::array<double, 3>& bound, BoundVerdict& verdict) {
  ++verdict.checked;
  bool outside = false;
  double ratio = 0;
  for (int c = 0; c < 3; ++c) {
    const double error = std::abs(color[c] - reference[c]);
    ratio = std::max(ratio, bound_ratio(error, bound[c]));
    verdict.largest_bound = std::max(verdict.largest_bound, bound[c]);
    if (!(error <= bound[c])) outside = true;
    if (bound[c] > 0) verdict.worst_bound_ratio = std::max(verdict.worst_bound_ratio, error / bound[c]);
    verdict.max_abs_error = std::max(verdict.max_abs_error, error);
    if (reference[c] != 0) verdict.max_rel_error = std::max(verdict.max_rel_error, error / std::abs(reference[c]));
  }
  if (outside) ++verdict.outside_bound;
  return ratio;
}

}  // namespace phongc
