#include "operations.h"

#include "precision.h"

namespace phongc::bound {
namespace {

using graph::Op;
using graph::Shape;

// Every result is written into its slot in place: a Value is 3 x 3 long
// doubles, and one built aside and copied over costs more than the
// arithmetic (x87's 80-bit stores are slow, and a copy that reads one back
// too soon stalls).

// out's shape and width, no truth, no sum begun into it.
void start(Value& out, Shape shape, graph::Width width) {
  out.shape = shape;
  out.width = width;
  out.truth = Truth{};
  out.compensating = false;
}

// Componentwise into out (in's shape and width), a scalar operand standing
// for all three components. A scalar is its component 0: no reader takes
// the other two of one.
template <typename F>
void each(const Instruction& in, const Value& a, const Value& b, Value& out, F f) {
  start(out, in.shape, in.width);
  out.c[0] = f(a[0], b[0]);
  if (in.shape != Shape::Vec3) return;
  out.c[1] = f(a[1], b[1]);
  out.c[2] = f(a[2], b[2]);
}
template <typename F>
void each(const Instruction& in, const Value& a, Value& out, F f) {
  each(in, a, a, out, [&](const Interval& x, const Interval&) { return f(x); });
}
void scalar(Value& out, graph::Width width, const Interval& x) {
  start(out, Shape::Scalar, width);
  out.c[0] = x;
}

void truth(Value& out, Truth t) {
  start(out, Shape::Bool, graph::Width::Binary32);
  out.truth = t;
}
bool overlap(const Interval& a, const Interval& b) { return a.lo <= b.hi && b.lo <= a.hi; }
bool surely_equal(const Interval& a, const Interval& b) { return is_exact(a) && is_exact(b) && a.v == b.v; }

void compare(Op op, const Value& a, const Value& b, Value& out) {
  const int n = a.shape == Shape::Vec3 || b.shape == Shape::Vec3 ? 3 : 1;
  Truth t{true, true, false};
  if (op == Op::Equal) {
    for (int i = 0; i < n; ++i) {
      t.exact = t.exact && a[i].v == b[i].v;
      t.can_be_true = t.can_be_true && overlap(a[i], b[i]);
      t.can_be_false = t.can_be_false || !surely_equal(a[i], b[i]);
    }
    return truth(out, t);
  }
  const Interval &x = a[0], &y = b[0];
  switch (op) {
    case Op::Less: return truth(out, {x.v < y.v, x.lo < y.hi, x.hi >= y.lo});
    case Op::Greater: return truth(out, {x.v > y.v, x.hi > y.lo, x.lo <= y.hi});
    case Op::GreaterEqual: return truth(out, {x.v >= y.v, x.hi >= y.lo, x.lo < y.hi});
    default: return truth(out, {});
  }
}

// Inherited from the multiplications and additions it is made of. The
// specification leaves the order of the two additions open: each partial
// sum is at most the sum of the products' sizes, and rounds by u of that at
// most, whichever order.
Interval dot(const Value& a, const Value& b, bool squares, const FloatFormat& f) {
  Interval s{0, 0, 0};
  Real size = 0;
  bool nonnegative = true;
  for (int i = 0; i < 3; ++i) {
    const Interval t = rounded(squares ? squared(a[i]) : product(a[i], b[i]), f);
    s = {s.v + t.v, s.lo + t.lo, s.hi + t.hi};
    size += std::max(std::abs(t.lo), std::abs(t.hi));
    nonnegative = nonnegative && t.lo >= 0;
  }
  if (s.lo == 0 && s.hi == 0) return s;
  const Real additions = 2 * (f.u * size + f.min_normal);
  s = {s.v, s.lo - additions, s.hi + additions};
  if (nonnegative) s.lo = std::max(s.lo, Real(0));
  if (s.hi > f.max) s.hi = kInfinity;
  if (s.lo < -f.max) s.lo = -kInfinity;
  return s;
}

Interval log1p_of(const Interval& a, const Precisions& precision) {
  // Called where z > -1 (the stable power returns first at h >= 1).
  auto log1p = [](Real z) { return z <= -1 ? Real(-kInfinity) : std::log1p(z); };
  Interval r = increasing(a, log1p);
  r.lo = kInfinity;
  r.hi = -kInfinity;
  const double from = static_cast<double>(std::max(a.lo, Real(-1))), to = static_cast<double>(a.hi);
  for (double z : Precisions::log1p_extremes(from, to)) {
    const Real value = log1p(z), own = precision.log1p(z);
    if (!std::isnan(value - own)) r.lo = std::min(r.lo, value - own);
    if (!std::isnan(value + own)) r.hi = std::max(r.hi, value + own);
  }
  return r;
}

// x^a for x >= 0 (the specular power's x is max(R.V, 0)): increasing in x
// for a > 0, monotone in a; the function's own error at both ends.
Interval power(const Value& x, const Value& a, const Precisions& precision) {
  const Interval &b = x[0], &alpha = a[0];
  auto at = [](Real base, Real exponent) { return std::pow(std::max(base, Real(0)), exponent); };
  Real lo = at(b.lo, alpha.lo), hi = at(b.hi, alpha.lo);
  if (alpha.hi != alpha.lo) {  // An exponent rounded into the tier: its four corners.
    const Real corners[] = {lo, hi, at(b.lo, alpha.hi), at(b.hi, alpha.hi)};
    lo = *std::min_element(corners, corners + 4);
    hi = *std::max_element(corners, corners + 4);
  }
  auto own_at = [&](Real base) {
    return precision.pow(static_cast<double>(std::max(base, Real(0))), static_cast<double>(alpha.v));
  };
  Real own = std::max(own_at(b.lo), own_at(b.hi));
  // x^a |log x|, in the allowance, peaks inside at x = e^(-1/a).
  if (alpha.v > 0) {
    const Real peak = std::exp(-1 / alpha.v);
    if (b.lo < peak && peak < b.hi) own = std::max(own, Real(own_at(peak)));
  }
  return Interval{at(b.v, alpha.v), lo - own, hi + own};
}

// One function per operation, each small enough that its interval
// arithmetic is inlined into it: in one function for all of them, the
// compiler called each component's arithmetic out of line.
void sum(const Instruction& in, const Value& a, const Value& b, const Value&, Value& out) {
  const FloatFormat& f = *in.format;
  each(in, a, b, out, [&](const Interval& x, const Interval& y) {
    return rounded({x.v + y.v, x.lo + y.lo, x.hi + y.hi}, f);
  });
}
void difference(const Instruction& in, const Value& a, const Value& b, const Value&, Value& out) {
  const FloatFormat& f = *in.format;
  each(in, a, b, out, [&](const Interval& x, const Interval& y) {
    return rounded({x.v - y.v, x.lo - y.hi, x.hi - y.lo}, f);
  });
}
// x * x of one value is a square, never negative: the interval of a product
// of two independent values would lose that.
void product_of(const Instruction& in, const Value& a, const Value& b, const Value&, Value& out) {
  const FloatFormat& f = *in.format;
  if (in.flag) return each(in, a, out, [&](const Interval& x) { return rounded(squared(x), f); });
  each(in, a, b, out, [&](const Interval& x, const Interval& y) { return rounded(product(x, y), f); });
}
void quotient_of(const Instruction& in, const Value& a, const Value& b, const Value&, Value& out) {
  const FloatFormat& f = *in.format;
  each(in, a, b, out,
       [&](const Interval& x, const Interval& y) { return widened(quotient(x, y), in.allowance, in.allowance, f); });
}
void negated(const Instruction& in, const Value& a, const Value&, const Value&, Value& out) {
  each(in, a, out, [](const Interval& x) { return Interval{-x.v, -x.hi, -x.lo}; });
}
void absolute(const Instruction& in, const Value& a, const Value&, const Value&, Value& out) {
  each(in, a, out, [](const Interval& x) {
    if (x.lo >= 0) return Interval{std::abs(x.v), x.lo, x.hi};
    if (x.hi <= 0) return Interval{std::abs(x.v), -x.hi, -x.lo};
    return Interval{std::abs(x.v), 0, std::max(-x.lo, x.hi)};
  });
}
void larger(const Instruction& in, const Value& a, const Value& b, const Value&, Value& out) {
  each(in, a, b, out, [](const Interval& x, const Interval& y) {
    return Interval{std::max(x.v, y.v), std::max(x.lo, y.lo), std::max(x.hi, y.hi)};
  });
}
// Of a vector (a scalar's is itself); an index beyond z promises nothing.
void component(const Instruction& in, const Value& a, const Value&, const Value&, Value& out) {
  if (in.index < 0 || in.index > 2) return scalar(out, in.width, anything(0));
  scalar(out, in.width, a[in.index]);
}
void dot_product(const Instruction& in, const Value& a, const Value& b, const Value&, Value& out) {
  scalar(out, in.width, dot(a, b, in.flag, *in.format));
}
void inverse_square_root(const Instruction& in, const Value& a, const Value&, const Value&, Value& out) {
  const FloatFormat& f = *in.format;
  each(in, a, out, [&](const Interval& x) {
    const Interval r{1 / std::sqrt(x.v), x.hi > 0 ? 1 / std::sqrt(x.hi) : kInfinity,
                     x.lo > 0 ? 1 / std::sqrt(x.lo) : kInfinity};
    return widened(r, in.allowance, in.allowance, f);
  });
}
void square_root(const Instruction& in, const Value& a, const Value&, const Value&, Value& out) {
  const FloatFormat& f = *in.format;
  each(in, a, out, [&](const Interval& x) {
    const Interval r = increasing(x, [](Real y) { return std::sqrt(std::max(y, Real(0))); });
    return widened(r, in.allowance, in.allowance, f);
  });
}
void exponential(const Instruction& in, const Value& a, const Value&, const Value&, Value& out) {
  const FloatFormat& f = *in.format;
  const Precisions precision(in.width);
  each(in, a, out, [&](const Interval& x) {
    const Interval r = increasing(x, [](Real y) { return std::exp(y); });
    // exp(-inf) = 0 exactly: nothing to widen by there.
    return widened(r, r.lo == 0 ? 0 : precision.exp(x.lo), precision.exp(x.hi), f);
  });
}
void log_one_plus(const Instruction& in, const Value& a, const Value&, const Value&, Value& out) {
  const Precisions precision(in.width);
  each(in, a, out, [&](const Interval& x) { return log1p_of(x, precision); });
}
void power_of(const Instruction& in, const Value& a, const Value& b, const Value&, Value& out) {
  scalar(out, in.width, power(a, b, Precisions(in.width)));
}
// Only a narrowing rounds; widening is exact.
void converted(const Instruction& in, const Value& a, const Value&, const Value&, Value& out) {
  const FloatFormat& f = *in.format;
  if (in.width < a.width) return each(in, a, out, [&](const Interval& x) { return rounded(x, f); });
  start(out, in.shape, in.width);
  for (int i = 0; i < (in.shape == Shape::Vec3 ? 3 : 1); ++i) out.c[i] = a[i];
}
void comparison(const Instruction& in, const Value& a, const Value& b, const Value&, Value& out) {
  compare(in.op, a, b, out);
}
void either(const Instruction&, const Value& a, const Value& b, const Value&, Value& out) {
  truth(out, {a.truth.exact || b.truth.exact, a.truth.can_be_true || b.truth.can_be_true,
              a.truth.can_be_false && b.truth.can_be_false});
}
void select(const Instruction&, const Value& a, const Value& b, const Value& c, Value& out) {
  const Truth t = a.truth;
  if (!t.can_be_false) out = b;
  else if (!t.can_be_true) out = c;
  else merged(t.exact ? b : c, t.exact ? c : b, out);
}
// Leaves and calls are compiled away (compile_walk.cpp): never run.
void nothing(const Instruction& in, const Value& a, const Value&, const Value&, Value& out) {
  each(in, a, out, [](const Interval&) { return anything(0); });
}

}  // namespace

void operate(const Instruction& in, const Value& a, const Value& b, const Value& c, Value& out) {
  switch (in.op) {
    case Op::Add: return sum(in, a, b, c, out);
    case Op::Sub: return difference(in, a, b, c, out);
    case Op::Mul: return product_of(in, a, b, c, out);
    case Op::Div: return quotient_of(in, a, b, c, out);
    case Op::Negate: return negated(in, a, b, c, out);
    case Op::Abs: return absolute(in, a, b, c, out);
    case Op::Max: return larger(in, a, b, c, out);
    case Op::Component: return component(in, a, b, c, out);
    case Op::Dot: return dot_product(in, a, b, c, out);
    case Op::InverseSqrt: return inverse_square_root(in, a, b, c, out);
    case Op::Sqrt: return square_root(in, a, b, c, out);
    case Op::Exp: return exponential(in, a, b, c, out);
    case Op::Log1p: return log_one_plus(in, a, b, c, out);
    case Op::Pow: return power_of(in, a, b, c, out);
    case Op::Convert: return converted(in, a, b, c, out);
    case Op::Equal:
    case Op::Less:
    case Op::Greater:
    case Op::GreaterEqual: return comparison(in, a, b, c, out);
    case Op::Or: return either(in, a, b, c, out);
    case Op::Select: return select(in, a, b, c, out);
    case Op::Parameter:
    case Op::Variable:
    case Op::Literal:
    case Op::SceneValue:
    case Op::Call: break;
  }
  nothing(in, a, b, c, out);
}

double allowance_of(graph::Op op, graph::Width width) {
  const Precisions precision(width);
  switch (op) {
    case Op::Div: return precision.division();
    case Op::InverseSqrt: return precision.inverse_sqrt();
    case Op::Sqrt: return precision.sqrt();
    default: return 0;
  }
}

void accumulate(Value& sum, const Value& term, bool compensated) {
  const FloatFormat& f = graph::format_of(sum.width);
  for (int i = 0; i < (sum.shape == Shape::Vec3 ? 3 : 1); ++i) {
    const Interval &a = sum.c[i], &b = term[i];
    const Interval exact_sum{a.v + b.v, a.lo + b.lo, a.hi + b.hi};
    if (!compensated) {
      sum.c[i] = rounded(exact_sum, f);
      continue;
    }
    // Kahan's sum errs by (2 u + O(n u^2)) of the sum of its terms' sizes,
    // the first value included (the shader drops the last compensation):
    // 3 u of each, for any n below 1/u.
    Real e = 3 * f.u * std::max(std::abs(b.lo), std::abs(b.hi));
    if (!sum.compensating) e += 3 * f.u * std::max(std::abs(a.lo), std::abs(a.hi));
    sum.c[i] = {exact_sum.v, exact_sum.lo - e, exact_sum.hi + e};
  }
  sum.compensating = sum.compensating || compensated;
}

void merged(const Value& taken, const Value& other, Value& out) {
  start(out, taken.shape, taken.width);
  out.truth = taken.truth;
  out.compensating = taken.compensating;
  for (int i = 0; i < (taken.shape == Shape::Vec3 ? 3 : 1); ++i) out.c[i] = hull(taken[i], other[i]);
}

void centred(const Value& v, Value& out) {
  start(out, v.shape, v.width);
  out.truth = v.truth;
  out.compensating = v.compensating;
  for (int i = 0; i < 3; ++i) out.c[i] = exact(v.c[i].v);
}

namespace {
double l1_radius(const Value& v) { return radius(v[0]) + radius(v[1]) + radius(v[2]); }
double length_of(const Value& v) { return static_cast<double>(std::hypot(v[0].v, v[1].v, v[2].v)); }
}  // namespace

void direction(graph::Width width, const Value& body, const Value& v, const Value* squared_length, Value& out) {
  out = body;
  const double input = l1_radius(v), length = length_of(v);
  if (length == 0 && input == 0) return;
  // A squared length off by more than a quarter has over- or underflowed
  // (the plain form outside plain_normalize_range): no promise.
  const double rho = squared_length ? radius((*squared_length)[0]) / (*squared_length)[0].v : 0;
  if (rho > 0.25) {
    for (Interval& c : out.c) c = anything(c.v);
    return;
  }
  // A computed unit vector's components lie within 1 + 16 u of 1 in size.
  const Real largest = 1 + 16 * graph::format_of(width).u;
  for (Interval& c : out.c) {
    if (!std::isfinite(c.lo) || !std::isfinite(c.hi)) continue;  // The body promised nothing: nor does its caller.
    if (length <= 2 * input) {
      // Within its own error of zero, the direction is anything.
      c = {c.v, -largest, largest};
      continue;
    }
    // The input's error moves the direction by input / length; the body's
    // own roundings, relative, are taken at v and so differ at the
    // shader's argument by their size times input / length too.
    Real widen = input / length + radius(c) * input / length;
    // v / sqrt(l2 (1 + r)) for |r| <= rho <= 1/4 moves by under rho/2 (1 + rho) of itself.
    widen += std::abs(c.v) * rho / 2 * (1 + rho);
    c = {c.v, std::max(c.lo - widen, -largest), std::min(c.hi + widen, largest)};
  }
}

void length(const Value& body, const Value& v, Value& out) {
  out = body;
  const double input = l1_radius(v), length = length_of(v);
  // |v| moves by |dv|_1 at most; the body's relative roundings by theirs of that.
  const Real widen = input + (length > 0 ? radius(out.c[0]) * input / length : 0);
  out.c[0] = {out.c[0].v, std::max(out.c[0].lo - widen, Real(0)), out.c[0].hi + widen};
}

}  // namespace phongc::bound
