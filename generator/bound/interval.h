#pragma once
// The walk's values: for each component, the model's exact value at the
// held inputs beside an interval of every value the shader may hold, and the
// interval arithmetic the operations are bounded with. Inline: the walk runs
// these a few hundred times per sample.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include "common/float_format.h"
#include "graph/graph.h"

namespace phongc::bound {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The walk's own arithmetic: x87's 64-bit significand, 11 bits beyond the
// widest format a shader computes in, so that its own roundings stay far
// below every rounding it bounds (see kWalkRounding). Not double, even where
// a step's inputs fit one: the pinned bounds (tests/bound) are these
// roundings', and a double step rounds elsewhere.
using Real = long double;
static_assert(std::numeric_limits<Real>::digits >= 64, "the walk needs more precision than binary64");

// One component: v, the model's value at the held inputs, and [lo, hi],
// every value the shader may hold for it. The bound is the larger distance
// from v to an end.
struct Interval {
  Real v = 0, lo = 0, hi = 0;
};
inline Interval exact(Real x) { return {x, x, x}; }
inline Interval anything(Real v) { return {v, -kInfinity, kInfinity}; }

// v is computed, not exact: each of the walk's operations rounds it by
// 2^-64 (the chain's x^127, the longest product, by under 2^-54 in all). And
// the check compares in double: the oracle's value and this bound each
// rounded to double, their difference rounded again. Where an interval
// collapses to a point away from v (a shortcut's returned 0 against the
// model's x^n) those roundings are all that separates the bound from the
// error: 2^-50 of |v| covers them; wherever the interval is wider its
// per-operation u of the shader's format dwarfs them.
inline constexpr Real kWalkRounding = 0x1p-50L;
inline double radius(const Interval& x) {
  if (std::isnan(x.lo) || std::isnan(x.hi) || std::isnan(x.v)) return kInfinity;
  return static_cast<double>(std::max(x.hi - x.v, x.v - x.lo));
}
// The bound of an output: its radius and the walk's own roundings.
inline double bound_of(const Interval& x) { return radius(x) + static_cast<double>(kWalkRounding * std::abs(x.v)); }
inline bool is_exact(const Interval& x) { return x.lo == x.v && x.hi == x.v; }

// A result within `relative` of every value in [lo, hi] (a function's ULP
// allowance), plus a flush to zero. It never changes a sign, and beyond the
// largest finite value it may be infinite.
inline Interval widened(Interval x, double relative_lo, double relative_hi, const FloatFormat& f) {
  if (std::isnan(x.lo) || std::isnan(x.hi)) return anything(x.v);
  Real lo = x.lo - relative_lo * std::abs(x.lo) - f.min_normal, hi = x.hi + relative_hi * std::abs(x.hi) + f.min_normal;
  if (std::isnan(lo)) lo = -kInfinity;  // inf - inf: an infinite end with no promise.
  if (std::isnan(hi)) hi = kInfinity;
  if (x.lo >= 0) lo = std::max(lo, Real(0));
  if (x.hi <= 0) hi = std::min(hi, Real(0));
  if (hi > f.max) hi = kInfinity;
  if (lo < -f.max) lo = -kInfinity;
  return {x.v, lo, hi};
}
// Rounding to nearest into f: |error| <= u |x| for a normal x, and a result
// below the smallest normal may be flushed to zero. An exact zero stays
// exact (x - x, 0 * y).
inline Interval rounded(Interval x, const FloatFormat& f) {
  if (x.lo == 0 && x.hi == 0) return x;
  return widened(x, f.u, f.u, f);
}
inline Interval hull(const Interval& taken, const Interval& other) {
  return {taken.v, std::min(taken.lo, other.lo), std::max(taken.hi, other.hi)};
}
// The least and the greatest of four ends: the first of equal ones, as
// std::min_element and std::max_element take it, but held in registers (an
// array of long doubles is stored and read back, which costs more than the
// products).
inline Interval ends_of(Real v, Real p0, Real p1, Real p2, Real p3) {
  Real lo = p0, hi = p0;
  if (p1 < lo) lo = p1;
  if (p2 < lo) lo = p2;
  if (p3 < lo) lo = p3;
  if (hi < p1) hi = p1;
  if (hi < p2) hi = p2;
  if (hi < p3) hi = p3;
  return {v, lo, hi};
}
inline bool any_nan(Real p0, Real p1, Real p2, Real p3) {
  return std::isnan(p0) || std::isnan(p1) || std::isnan(p2) || std::isnan(p3);
}
// Whether x's ends are v itself, bit for bit: a value no rounding has
// widened yet (a centre, which a Direction body divides by its largest
// component: see quotient). Of the 16 bytes of a Real the first 10 are x87's 80 bits, the
// rest padding.
inline bool is_point(const Interval& x) {
  constexpr std::size_t kBits80 = 10;
  return std::memcmp(&x.lo, &x.v, kBits80) == 0 && std::memcmp(&x.hi, &x.v, kBits80) == 0;
}
inline Interval product(const Interval& a, const Interval& b) {
  const Real p0 = a.lo * b.lo, p1 = a.lo * b.hi, p2 = a.hi * b.lo, p3 = a.hi * b.hi;
  if (any_nan(p0, p1, p2, p3)) return anything(a.v * b.v);  // 0 * inf: an operand with no promise gives none.
  return ends_of(a.v * b.v, p0, p1, p2, p3);
}
inline Interval squared(const Interval& a) {
  const Real lo = a.lo > 0 ? a.lo * a.lo : a.hi < 0 ? a.hi * a.hi : 0;
  return {a.v * a.v, lo, std::max(a.lo * a.lo, a.hi * a.hi)};
}
inline Interval quotient(const Interval& a, const Interval& b) {
  if (is_point(a) && is_point(b)) {
    // The four ends' quotients are a.v / b.v's, bit for bit: one division, not five.
    const Real q = a.v / b.v;
    if ((b.v <= 0 && b.v >= 0) || std::isnan(q)) return anything(q);
    return {q, q, q};
  }
  if (b.lo <= 0 && b.hi >= 0) return anything(a.v / b.v);
  const Real p0 = a.lo / b.lo, p1 = a.lo / b.hi, p2 = a.hi / b.lo, p3 = a.hi / b.hi;
  if (any_nan(p0, p1, p2, p3)) return anything(a.v / b.v);
  return ends_of(a.v / b.v, p0, p1, p2, p3);
}
// f increasing on [lo, hi]: f's values there.
template <typename F>
Interval increasing(const Interval& x, F f) {
  return {f(x.v), f(x.lo), f(x.hi)};
}

// A condition: its value at the exact inputs, and which values the shader's may take.
struct Truth {
  bool exact = false;
  bool can_be_true = false;
  bool can_be_false = true;
};

// What one expression evaluates to: a scalar (component 0, standing for all
// three where it meets a vector), a vector, or a condition.
struct Value {
  graph::Shape shape = graph::Shape::Scalar;
  graph::Width width = graph::Width::Binary32;
  std::array<Interval, 3> c{};
  Truth truth;
  bool compensating = false;  // A Kahan sum has begun into it (its first value counted once).
  const Interval& operator[](int i) const { return c[shape == graph::Shape::Vec3 ? i : 0]; }
};
inline Value value_of(graph::Shape shape, graph::Width width, Interval x = {}) {
  Value v;
  v.shape = shape;
  v.width = width;
  v.c = {x, x, x};
  return v;
}

}  // namespace phongc::bound
