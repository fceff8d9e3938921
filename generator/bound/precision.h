#pragma once
// The precision of each operation as the Vulkan specification states it
// (Precision and Operation of SPIR-V Instructions), and of the library's
// functions as their code in templates/lighting.glsl.mustache proves it:
// the allowance the walk widens each operation's interval by.
#include <cmath>

#include <boost/container/small_vector.hpp>

#include "graph/graph.h"
#include "interval.h"

namespace phongc::bound {

class Precisions {
 public:
  explicit Precisions(graph::Width w) : f_(graph::format_of(w)), width_(w) {}
  // Division: 2.5 ULP, 5 u relative.
  double division() const { return 5 * f_.u; }
  // inversesqrt: 2 ULP.
  double inverse_sqrt() const { return 4 * f_.u; }
  // sqrt: inherited from 1 / inversesqrt: 2 ULP and 2.5 ULP.
  double sqrt() const { return 9 * f_.u; }
  // exp(y): (3 + 2|y|) ULP, fp16 (1 + 2|y|); phongc_exp64: its series leaves
  // under 2^-56, its roundings a few u: 8 u.
  double exp(double y) const {
    if (width_ == graph::Width::Binary64) return 8 * f_.u;
    if (std::isinf(y)) return kInfinity;
    const double ulps = (width_ == graph::Width::Binary16 ? 1 : 3) + 2 * std::abs(y / std::log(2.0));
    return 2 * ulps * f_.u;
  }
  // log(x) and log2(x) alike: 3 ULP outside [0.5, 2], 2^-21 (fp16: 2^-7)
  // absolute inside. `log2` says the error is log2's, in natural-log units
  // (times ln 2): pow's y = a log2 x.
  double log_absolute(double x, bool log2 = false) const {
    const double inside = (width_ == graph::Width::Binary16 ? 0x1p-7 : 0x1p-21) * (log2 ? std::log(2.0) : 1.0);
    if (x >= 0.5 && x <= 2) return inside;
    return 6 * f_.u * std::abs(std::log(x));
  }
  // phongc_log1p(z), absolute: phongc_log64's is relative to its result
  // (m - 1 is exact, the series and its sum round a few times), and so is
  // Goldberg's correction: 8 u. The series below |z| = 1/16: 12 u relative.
  // Elsewhere Goldberg's log(u) z / (u - 1): the builtin log's absolute
  // error times z / w (within a few u of 1), then the quotient (2.5 ULP),
  // the product and Goldberg's own few u: 8 u of the result.
  double log1p(double z) const {
    if (width_ == graph::Width::Binary64) return 8 * f_.u * std::abs(std::log1p(z));
    if (std::abs(z) < 0.0625) return 12 * f_.u * std::abs(std::log1p(z));
    return log_absolute(1 + z) * (1 + 4 * f_.u) + 8 * f_.u * std::abs(std::log1p(z));
  }
  // The points of [lo, hi] where phongc_log1p's value minus or plus its
  // allowance is least or greatest: log1p increases far faster than its
  // allowance changes, except where the branch or log's allowance jumps, so
  // the ends and both sides of each jump.
  static boost::container::small_vector<double, 14> log1p_extremes(double lo, double hi) {
    boost::container::small_vector<double, 14> out{lo, hi};
    for (double b : {-0.5, -0.0625, 0.0625, 1.0})
      if (lo <= b && b <= hi)
        for (double z : {std::nextafter(b, -2.0), b, std::nextafter(b, 2.0)})
          if (lo <= z && z <= hi) out.push_back(z);
    return out;
  }
  // pow(x, a) = exp2(a log2 x): the function's own error at x, absolute.
  double pow(double x, double a) const {
    if (x == 0) return 0;
    const double r = std::pow(x, a), y = a * std::log(x);
    const double e_log =
        width_ == graph::Width::Binary64 ? 8 * f_.u * (1 + std::abs(std::log(x))) : log_absolute(x, true);
    return r * (a * e_log + f_.u * std::abs(y) + exp(y)) + f_.min_normal;
  }

 private:
  const FloatFormat& f_;
  graph::Width width_;
};

}  // namespace phongc::bound
