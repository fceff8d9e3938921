#include "reference/half.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/float_format.h"

namespace phongc {
namespace {

// binary16's facts (its bits and exponent range) are common/float_format.h's;
// how to round to it is this file's own: the reference evaluator implements
// binary16 rounding itself, sharing no code with what it judges.
constexpr int kHalfDigits = kBinary16.significand_bits;
constexpr int kHalfMinExponent = kBinary16.min_exponent;
// The rounding's overflow threshold: the largest half plus half its spacing
// (2^(15 - 10) = 32); a tie there rounds to the next power of two, 65536,
// which is out of range.
constexpr double kHalfOverflow = 65520;
static_assert(kHalfOverflow == kBinary16.max + 0.5 * kBinary16.epsilon * 0x1p15);

}  // namespace

double round_to_half(double x) {
  if (std::isnan(x)) return x;
  const double a = std::fabs(x);
  if (a >= kHalfOverflow) return std::copysign(std::numeric_limits<double>::infinity(), x);
  if (a == 0) return x;
  // a = f 2^e with f in [0.5, 1): a lies in the binade [2^(e-1), 2^e), where
  // binary16 numbers are spaced 2^(e-1 - (kHalfDigits-1)); below 2^-14 the
  // spacing stays that of the subnormals, 2^-24.
  int e = 0;
  (void)std::frexp(a, &e);
  const int spacing_exponent = std::max(e - 1, kHalfMinExponent) - (kHalfDigits - 1);
  // Scaling by a power of two is exact (the result is at most 2^11, far from
  // the range's ends), and so is the fractional part below.
  const double scaled = std::ldexp(a, -spacing_exponent);
  double whole = std::floor(scaled);
  const double fraction = scaled - whole;
  if (fraction > 0.5 || (fraction == 0.5 && std::fmod(whole, 2) != 0)) whole += 1;
  // whole <= 2^11: a carry into the next binade gives its power of two, still exact.
  return std::copysign(std::ldexp(whole, spacing_exponent), x);
}

}  // namespace phongc
