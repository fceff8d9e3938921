#pragma once
// The facts of the IEEE 754 binary formats a shader computes in, one
// description per format, and which of them each precision tier uses. Every
// stage that reasons about rounding (the analysis, the error bound, the
// tolerance, the metrics, the fp16 rounding of the reference) reads them here.
#include <limits>
#include <string_view>

#include "common/precision.h"

namespace phongc {

struct FloatFormat {
  std::string_view name;  // "binary16", "binary32", "binary64"
  int significand_bits;   // p, the leading one included: 11, 24, 53.
  int min_exponent;       // e of the smallest normal 2^e.
  int max_exponent;       // e of the top binade [2^e, 2^(e+1)).
  double u;               // Unit roundoff 2^-p: half an ULP of 1, relative (round to nearest).
  double epsilon;         // 2^(1-p): the ULP of 1, the gap from 1 to the next number.
  double min_normal;      // 2^min_exponent; below it lavapipe may flush to zero.
  double min_subnormal;   // 2^(min_exponent - p + 1): the spacing below min_normal.
  double max;             // The largest finite number, (2 - 2^(1-p)) 2^max_exponent.

  bool operator==(const FloatFormat&) const = default;
};

// One format from its significand bits and exponent range: every derived
// fact follows from the three, so they cannot disagree with one another.
constexpr FloatFormat float_format(std::string_view name, int significand_bits, int min_exponent, int max_exponent) {
  auto two_to = [](int e) {  // Exact: a power of two in double's range.
    double x = 1;
    for (; e > 0; --e) x *= 2;
    for (; e < 0; ++e) x /= 2;
    return x;
  };
  return {name,
          significand_bits,
          min_exponent,
          max_exponent,
          two_to(-significand_bits),
          two_to(1 - significand_bits),
          two_to(min_exponent),
          two_to(min_exponent - significand_bits + 1),
          (2 - two_to(1 - significand_bits)) * two_to(max_exponent)};
}

inline constexpr FloatFormat kBinary16 = float_format("binary16", 11, -14, 15);
inline constexpr FloatFormat kBinary32 = float_format("binary32", 24, -126, 127);
inline constexpr FloatFormat kBinary64 = float_format("binary64", 53, -1022, 1023);

// float and double are these formats on every platform phongc builds on; the
// compiler's own description must agree with the one above.
template <typename T>
constexpr bool describes(const FloatFormat& f) {
  using L = std::numeric_limits<T>;
  return L::is_iec559 && L::digits == f.significand_bits && L::min_exponent - 1 == f.min_exponent &&
         L::max_exponent - 1 == f.max_exponent && L::epsilon() == f.epsilon && L::min() == f.min_normal &&
         L::denorm_min() == f.min_subnormal && L::max() == f.max;
}
static_assert(describes<float>(kBinary32));
static_assert(describes<double>(kBinary64));
static_assert(kBinary16.max == 65504 && kBinary16.min_normal == 0x1p-14 && kBinary16.min_subnormal == 0x1p-24);

// The format a tier computes its geometry in (directions, dot products, the
// specular power): binary16 for fp16, binary32 for fp32, binary64 for fp64.
constexpr const FloatFormat& format_of(Precision precision) {
  switch (precision) {
    case Precision::Fp16: return kBinary16;
    case Precision::Fp32: return kBinary32;
    case Precision::Fp64: return kBinary64;
  }
  return kBinary32;
}

// The format a tier holds its constants, positions and sums in: fp16 keeps
// them in binary32 (docs/accuracy.md), the others in their own.
constexpr const FloatFormat& constants_format_of(Precision precision) {
  return precision == Precision::Fp64 ? kBinary64 : kBinary32;
}

}  // namespace phongc
