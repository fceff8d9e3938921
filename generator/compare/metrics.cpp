#include "compare/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace phongc {
namespace {

double unit_clamp(double x) { return std::clamp(x, 0.0, 1.0); }
double code8(double x) { return std::round(unit_clamp(x) * 255); }

// The k-th smallest, k = ceil(per_mille n / 1000) >= 1, of the sorted values.
double nearest_rank(const std::vector<double>& sorted, std::size_t per_mille) {
  if (sorted.empty()) return 0;
  const std::size_t n = sorted.size();
  const std::size_t k = std::max<std::size_t>(1, (per_mille * n + 999) / 1000);
  return sorted[k - 1];
}

}  // namespace

double ulp_of(double x, const FloatFormat& f) {
  if (!std::isfinite(x)) return std::numeric_limits<double>::quiet_NaN();
  int e = 0;
  // |x| = m 2^e with m in [0.5, 1), so |x| lies in [2^(e-1), 2^e); 0 gives e = 0,
  // which the clamp to the subnormal range below covers.
  (void)std::frexp(x, &e);
  const int binade = x == 0 ? f.min_exponent : std::clamp(e - 1, f.min_exponent, f.max_exponent);
  return std::ldexp(1.0, binade - (f.significand_bits - 1));
}

ErrorMetrics measure_errors(const std::vector<std::array<double, 3>>& actual,
                            const std::vector<std::array<double, 3>>& oracle, const FloatFormat& format) {
  if (actual.size() != oracle.size())
    throw std::invalid_argument("measure_errors: " + std::to_string(actual.size()) + " actual colours but " +
                                std::to_string(oracle.size()) + " oracle colours");
  ErrorMetrics m;
  m.samples = actual.size();
  std::vector<double> relative;
  relative.reserve(3 * actual.size());
  for (std::size_t i = 0; i < actual.size(); ++i) {
    bool finite = true;
    for (int c = 0; c < 3; ++c) finite = finite && std::isfinite(actual[i][c]) && std::isfinite(oracle[i][c]);
    if (!finite) {
      ++m.non_finite;
      continue;
    }
    bool code_differs = false;
    for (int c = 0; c < 3; ++c) {
      const double a = actual[i][c], o = oracle[i][c];
      const double error = std::abs(a - o);
      if (o != 0) relative.push_back(error / std::abs(o));
      m.max_ulp = std::max(m.max_ulp, error / ulp_of(o, format));
      m.max_lsb8 = std::max(m.max_lsb8, std::abs(unit_clamp(a) - unit_clamp(o)) * 255);
      if (code8(a) != code8(o)) code_differs = true;
    }
    if (code_differs) ++m.off_by_one_code;
  }
  std::sort(relative.begin(), relative.end());
  if (!relative.empty()) m.max_rel = relative.back();
  m.p999_rel = nearest_rank(relative, 999);
  m.median_rel = nearest_rank(relative, 500);
  return m;
}

}  // namespace phongc
