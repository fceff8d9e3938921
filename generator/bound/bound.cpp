#include "bound/bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <boost/container/small_vector.hpp>

#include "common/float_format.h"
#include "graph/lower.h"
#include "scene/ambient.h"

namespace phongc {
namespace {

// The walker reads every kind of the graph's vocabulary.
using namespace graph;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The walk's own arithmetic: x87's 64-bit significand, 11 bits beyond the
// widest format a shader computes in, so that its own roundings stay far
// below every rounding it bounds (see kWalkRounding).
using Real = long double;
static_assert(std::numeric_limits<Real>::digits >= 64, "the walk needs more precision than binary64");

// One component: v, the model's value at the held inputs, and [lo, hi],
// every value the shader may hold for it. The bound is the larger distance
// from v to an end.
struct Interval {
  Real v = 0, lo = 0, hi = 0;
};
Interval exact(Real x) { return {x, x, x}; }
Interval anything(Real v) { return {v, -kInfinity, kInfinity}; }

// v is computed, not exact: each of the walk's operations rounds it by
// 2^-64 (the chain's x^127, the longest product, by under 2^-54 in all). And
// the check compares in double: the oracle's value and this bound each
// rounded to double, their difference rounded again. Where an interval
// collapses to a point away from v (a shortcut's returned 0 against the
// model's x^n) those roundings are all that separates the bound from the
// error: 2^-50 of |v| covers them; wherever the interval is wider its
// per-operation u of the shader's format dwarfs them.
constexpr Real kWalkRounding = 0x1p-50L;
double radius(const Interval& x) {
  if (std::isnan(x.lo) || std::isnan(x.hi) || std::isnan(x.v)) return kInfinity;
  return static_cast<double>(std::max(x.hi - x.v, x.v - x.lo));
}
// The bound of an output: its radius and the walk's own roundings.
double bound_of(const Interval& x) { return radius(x) + static_cast<double>(kWalkRounding * std::abs(x.v)); }
bool is_exact(const Interval& x) { return x.lo == x.v && x.hi == x.v; }

// A condition: its value at the exact inputs, and which values the shader's may take.
struct Truth {
  bool exact = false;
  bool can_be_true = false;
  bool can_be_false = true;
};

struct Value {
  Shape shape = Shape::Scalar;
  Width width = Width::Binary32;
  std::array<Interval, 3> c{};
  Truth truth;
  bool compensating = false;  // A Kahan sum has begun into it (its first value counted once).
  const Interval& operator[](int i) const { return c[shape == Shape::Vec3 ? i : 0]; }
};
Value value_of(Shape shape, Width width, Interval x = {}) {
  Value v;
  v.shape = shape;
  v.width = width;
  v.c = {x, x, x};
  return v;
}

// A result within `relative` of every value in [lo, hi] (a function's ULP
// allowance), plus a flush to zero. It never changes a sign, and beyond the
// largest finite value it may be infinite.
Interval widened(Interval x, double relative_lo, double relative_hi, const FloatFormat& f) {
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
Interval rounded(Interval x, const FloatFormat& f) {
  if (x.lo == 0 && x.hi == 0) return x;
  return widened(x, f.u, f.u, f);
}
Interval hull(const Interval& taken, const Interval& other) {
  return {taken.v, std::min(taken.lo, other.lo), std::max(taken.hi, other.hi)};
}
Interval product(const Interval& a, const Interval& b) {
  const Real p[] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  for (Real x : p)
    if (std::isnan(x)) return anything(a.v * b.v);  // 0 * inf: an operand with no promise gives none.
  return {a.v * b.v, *std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}
Interval squared(const Interval& a) {
  const Real lo = a.lo > 0 ? a.lo * a.lo : a.hi < 0 ? a.hi * a.hi : 0;
  return {a.v * a.v, lo, std::max(a.lo * a.lo, a.hi * a.hi)};
}
Interval quotient(const Interval& a, const Interval& b) {
  if (b.lo <= 0 && b.hi >= 0) return anything(a.v / b.v);
  const Real p[] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
  for (Real x : p)
    if (std::isnan(x)) return anything(a.v / b.v);
  return {a.v / b.v, *std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}
// f increasing on [lo, hi]: f's values there.
template <typename F>
Interval increasing(const Interval& x, F f) {
  return {f(x.v), f(x.lo), f(x.hi)};
}

// The precision of each operation as the Vulkan specification states it
// (Precision and Operation of SPIR-V Instructions), and of the library's
// functions as their code in templates/lighting.glsl.mustache proves it.
class Precisions {
 public:
  explicit Precisions(Width w) : f_(graph::format_of(w)), width_(w) {}
  // Division: 2.5 ULP, 5 u relative.
  double division() const { return 5 * f_.u; }
  // inversesqrt: 2 ULP.
  double inverse_sqrt() const { return 4 * f_.u; }
  // sqrt: inherited from 1 / inversesqrt: 2 ULP and 2.5 ULP.
  double sqrt() const { return 9 * f_.u; }
  // exp(y): (3 + 2|y|) ULP, fp16 (1 + 2|y|); phongc_exp64: its series leaves
  // under 2^-56, its roundings a few u: 8 u.
  double exp(double y) const {
    if (width_ == Width::Binary64) return 8 * f_.u;
    if (std::isinf(y)) return kInfinity;
    const double ulps = (width_ == Width::Binary16 ? 1 : 3) + 2 * std::abs(y / std::log(2.0));
    return 2 * ulps * f_.u;
  }
  // log(x) and log2(x) alike: 3 ULP outside [0.5, 2], 2^-21 (fp16: 2^-7)
  // absolute inside. `log2` says the error is log2's, in natural-log units
  // (times ln 2): pow's y = a log2 x.
  double log_absolute(double x, bool log2 = false) const {
    const double inside = (width_ == Width::Binary16 ? 0x1p-7 : 0x1p-21) * (log2 ? std::log(2.0) : 1.0);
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
    if (width_ == Width::Binary64) return 8 * f_.u * std::abs(std::log1p(z));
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
    const double e_log = width_ == Width::Binary64 ? 8 * f_.u * (1 + std::abs(std::log(x))) : log_absolute(x, true);
    return r * (a * e_log + f_.u * std::abs(y) + exp(y)) + f_.min_normal;
  }

 private:
  const FloatFormat& f_;
  Width width_;
};

// Small and on the stack: the walk runs a few calls per sample for thousands
// of samples, and a heap allocation each (worse under AddressSanitizer) cost
// more than the arithmetic.
using Args = boost::container::small_vector<Value, 4>;

class Walker {
 public:
  Walker(const graph::Program& program, const Scene& scene) : p_(program), scene_(scene) {}

  std::array<double, 3> at(const Sample& s) {
    sample_ = &s;
    const graph::Function& lighting = p_.functions[static_cast<std::size_t>(p_.lighting)];
    Args args;
    for (const auto& parameter : lighting.parameters) args.push_back(parameter_value(parameter));
    const Value out = call(lighting, args);
    return {bound_of(out[0]), bound_of(out[1]), bound_of(out[2])};
  }

 private:
  using Env = boost::container::small_vector<std::pair<std::string, Value>, 24>;

  Value parameter_value(const graph::Parameter& parameter) const {
    const auto& x = parameter.name == "position" ? sample_->position
                    : parameter.name == "normal" ? sample_->normal
                                                 : sample_->color;
    Value v = value_of(Shape::Vec3, parameter.width);
    for (int i = 0; i < 3; ++i) v.c[i] = exact(x[i]);
    return v;
  }

  static const Value& lookup(const Env& env, const std::string& name) {
    for (auto it = env.rbegin(); it != env.rend(); ++it)
      if (it->first == name) return it->second;
    static const Value none = value_of(Shape::Scalar, Width::Binary32, anything(0));
    return none;
  }

  // Componentwise, a scalar operand standing for all three components.
  template <typename F>
  Value each(const Expr& e, const Value& a, const Value& b, F f) const {
    Value out = value_of(e.shape, e.width);
    for (int i = 0; i < (e.shape == Shape::Vec3 ? 3 : 1); ++i) out.c[i] = f(a[i], b[i]);
    return out;
  }
  template <typename F>
  Value each(const Expr& e, const Value& a, F f) const {
    return each(e, a, a, [&](const Interval& x, const Interval&) { return f(x); });
  }

  static Value truth(Truth t) {
    Value v = value_of(Shape::Bool, Width::Binary32);
    v.truth = t;
    return v;
  }
  static bool overlap(const Interval& a, const Interval& b) { return a.lo <= b.hi && b.lo <= a.hi; }
  static bool surely_equal(const Interval& a, const Interval& b) {
    return is_exact(a) && is_exact(b) && a.v == b.v;
  }

  Value compare(const Expr& e, const Value& a, const Value& b) const {
    const int n = a.shape == Shape::Vec3 || b.shape == Shape::Vec3 ? 3 : 1;
    Truth t{true, true, false};
    if (e.op == Op::Equal) {
      for (int i = 0; i < n; ++i) {
        t.exact = t.exact && a[i].v == b[i].v;
        t.can_be_true = t.can_be_true && overlap(a[i], b[i]);
        t.can_be_false = t.can_be_false || !surely_equal(a[i], b[i]);
      }
      return truth(t);
    }
    const Interval &x = a[0], &y = b[0];
    switch (e.op) {
      case Op::Less: return truth({x.v < y.v, x.lo < y.hi, x.hi >= y.lo});
      case Op::Greater: return truth({x.v > y.v, x.hi > y.lo, x.lo <= y.hi});
      case Op::GreaterEqual: return truth({x.v >= y.v, x.hi >= y.lo, x.lo < y.hi});
      default: return truth({});
    }
  }

  Value scene_value(const Expr& e) const {
    const graph::SceneValueRef& ref = e.scene;
    const Material& m = scene_.material;
    const std::size_t light = ref.light.loop ? loop_index_ : ref.light.index;
    const bool point = ref.light.kind == graph::LightRef::Kind::Point;
    auto field_of = [](const Coefficient& ambient, const Coefficient& diffuse, const Coefficient& specular,
                       graph::Field f) -> const Rgb& {
      return f == graph::Field::Ambient ? ambient.value : f == graph::Field::Diffuse ? diffuse.value : specular.value;
    };
    auto intensity = [&]() -> Rgb {
      if (ref.light.kind == graph::LightRef::Kind::None) return total_ambient(scene_);
      const auto pick = [&](const auto& l) { return ref.field == graph::Field::Diffuse ? l.diffuse : l.specular; };
      return point ? pick(scene_.point_lights.at(light)) : pick(scene_.directional_lights.at(light));
    };
    std::array<double, 3> x{};
    const FloatFormat& f = graph::format_of(e.width);
    switch (ref.quantity) {
      case Quantity::Camera: x = scene_.camera; break;
      case Quantity::LightPosition: x = scene_.point_lights.at(light).position; break;
      case Quantity::LightDirection: x = scene_.directional_lights.at(light).direction; break;
      case Quantity::Material: x = field_of(m.ambient, m.diffuse, m.specular, ref.field); break;
      case Quantity::Intensity: x = intensity(); break;
      case Quantity::Shininess: x = {m.shininess, m.shininess, m.shininess}; break;
      case Quantity::Color: x = m.textured() ? Rgb{1, 1, 1} : std::get<Rgb>(m.color); break;
      case Quantity::ToLight: {
        // The literal the analysis normalised in double, as the shader holds
        // it, beside the exact unit vector of the held direction.
        const Vec3& d = scene_.directional_lights.at(light).direction;
        const Real length = std::hypot(Real(d[0]), Real(d[1]), Real(d[2]));
        Value out = value_of(e.shape, e.width);
        for (int i = 0; i < 3; ++i) out.c[i] = held_literal(-d[i] / length, ref.value[i], e.width);
        return out;
      }
      case Quantity::Folded: {
        // A product of held values folded in double and rounded once, against
        // the reference's product of the separately held factors: 4 u apart at most.
        const Rgb light_factor = ref.folds_light ? intensity() : Rgb{1, 1, 1};
        const Rgb& material = field_of(m.ambient, m.diffuse, m.specular, ref.field);
        Value out = value_of(e.shape, e.width);
        for (int i = 0; i < 3; ++i) {
          const int c = e.shape == Shape::Vec3 ? i : 0;
          Real v = light_factor[c];
          if (ref.folds_material) v *= material[c];
          if (ref.folds_color) v *= std::get<Rgb>(m.color)[c];
          const Real e4 = 4 * f.u * std::abs(v);
          out.c[i] = {v, v - e4, v + e4};
        }
        return out;
      }
    }
    // Values the block holds as fp32 (the held scene's own: exact), or a literal of one.
    Value out = value_of(e.shape, e.width);
    for (int i = 0; i < 3; ++i) out.c[i] = held_literal(x[i], x[i], e.width);
    return out;
  }

  static bool representable(double x, const FloatFormat& f) {
    if (x == 0) return true;
    int exponent = 0;
    const double m = std::frexp(std::abs(x), &exponent);  // x = m 2^exponent, m in [0.5, 1).
    if (exponent - 1 < f.min_exponent || exponent - 1 > f.max_exponent) return false;
    const double scaled = std::ldexp(m, f.significand_bits);
    return scaled == std::floor(scaled);
  }

  Value literal(const Expr& e) const { return value_of(e.shape, e.width, held_literal(e.number, e.number, e.width)); }

  // A literal as the shader holds it: `printed` (emit's text reads back as
  // its float or double exactly), which the compiler rounds into the width:
  // half through the float whose text is printed, so twice. Beside `model`,
  // the value it stands for.
  static Interval held_literal(Real model, double printed, Width width) {
    const Interval x{model, std::min(model, Real(printed)), std::max(model, Real(printed))};
    if (width == Width::Binary64) return x;
    const float as_float = static_cast<float>(printed);
    const bool float_exact = static_cast<double>(as_float) == printed;
    if (width == Width::Binary32 && float_exact) return x;
    if (width == Width::Binary16 && float_exact && representable(printed, kBinary16)) return x;
    const FloatFormat& f = graph::format_of(width);
    const double u = f.u + (width == Width::Binary16 ? kBinary32.u : 0);
    return widened(x, u, u, f);
  }

  Value evaluate(ExprId id, const Env& env) {
    const Expr& e = p_.at(id);
    const FloatFormat& f = graph::format_of(e.width);
    const Precisions precision(e.width);
    auto arg = [&](std::size_t i) { return evaluate(e.args[i], env); };
    switch (e.op) {
      case Op::Parameter:
      case Op::Variable: return lookup(env, e.name);
      case Op::Literal: return literal(e);
      case Op::SceneValue: return scene_value(e);
      case Op::Add:
        return each(e, arg(0), arg(1), [&](const Interval& a, const Interval& b) {
          return rounded({a.v + b.v, a.lo + b.lo, a.hi + b.hi}, f);
        });
      case Op::Sub:
        return each(e, arg(0), arg(1), [&](const Interval& a, const Interval& b) {
          return rounded({a.v - b.v, a.lo - b.hi, a.hi - b.lo}, f);
        });
      case Op::Mul: {
        // x * x of one value is a square, never negative: the interval of a
        // product of two independent values would lose that.
        const bool square = e.args[0] == e.args[1];
        return each(e, arg(0), arg(1), [&](const Interval& a, const Interval& b) {
          return rounded(square ? squared(a) : product(a, b), f);
        });
      }
      case Op::Div:
        return each(e, arg(0), arg(1), [&](const Interval& a, const Interval& b) {
          const Interval q = quotient(a, b);
          return widened(q, precision.division(), precision.division(), f);
        });
      case Op::Negate: return each(e, arg(0), [](const Interval& a) { return Interval{-a.v, -a.hi, -a.lo}; });
      case Op::Abs:
        return each(e, arg(0), [](const Interval& a) {
          if (a.lo >= 0) return Interval{std::abs(a.v), a.lo, a.hi};
          if (a.hi <= 0) return Interval{std::abs(a.v), -a.hi, -a.lo};
          return Interval{std::abs(a.v), 0, std::max(-a.lo, a.hi)};
        });
      case Op::Max:
        return each(e, arg(0), arg(1), [](const Interval& a, const Interval& b) {
          return Interval{std::max(a.v, b.v), std::max(a.lo, b.lo), std::max(a.hi, b.hi)};
        });
      case Op::Component: {
        const Value v = arg(0);
        return value_of(Shape::Scalar, e.width, v.c[e.index]);
      }
      case Op::Dot: {
        // Inherited from the multiplications and additions it is made of.
        // The specification leaves the order of the two additions open: each
        // partial sum is at most the sum of the products' sizes, and rounds
        // by u of that at most, whichever order.
        const Value a = arg(0), b = arg(1);
        const bool squares = e.args[0] == e.args[1];  // dot(v, v): each product a square.
        Interval s{0, 0, 0};
        Real size = 0;
        bool nonnegative = true;
        for (int i = 0; i < 3; ++i) {
          const Interval t = rounded(squares ? squared(a[i]) : product(a[i], b[i]), f);
          s = {s.v + t.v, s.lo + t.lo, s.hi + t.hi};
          size += std::max(std::abs(t.lo), std::abs(t.hi));
          nonnegative = nonnegative && t.lo >= 0;
        }
        if (s.lo == 0 && s.hi == 0) return value_of(Shape::Scalar, e.width, s);
        const Real additions = 2 * (f.u * size + f.min_normal);
        s = {s.v, s.lo - additions, s.hi + additions};
        if (nonnegative) s.lo = std::max(s.lo, Real(0));
        if (s.hi > f.max) s.hi = kInfinity;
        if (s.lo < -f.max) s.lo = -kInfinity;
        return value_of(Shape::Scalar, e.width, s);
      }
      case Op::InverseSqrt:
        return each(e, arg(0), [&](const Interval& a) {
          const Interval r{1 / std::sqrt(a.v), a.hi > 0 ? 1 / std::sqrt(a.hi) : kInfinity,
                           a.lo > 0 ? 1 / std::sqrt(a.lo) : kInfinity};
          return widened(r, precision.inverse_sqrt(), precision.inverse_sqrt(), f);
        });
      case Op::Sqrt:
        return each(e, arg(0), [&](const Interval& a) {
          const Interval r = increasing(a, [](Real x) { return std::sqrt(std::max(x, Real(0))); });
          return widened(r, precision.sqrt(), precision.sqrt(), f);
        });
      case Op::Exp:
        return each(e, arg(0), [&](const Interval& a) {
          const Interval r = increasing(a, [](Real y) { return std::exp(y); });
          // exp(-inf) = 0 exactly: nothing to widen by there.
          return widened(r, r.lo == 0 ? 0 : precision.exp(a.lo), precision.exp(a.hi), f);
        });
      case Op::Log1p:
        return each(e, arg(0), [&](const Interval& a) {
          // Called where z > -1 (the stable power returns first at h >= 1).
          auto log1p = [](Real z) { return z <= -1 ? Real(-kInfinity) : std::log1p(z); };
          Interval r = increasing(a, log1p);
          r.lo = kInfinity;
          r.hi = -kInfinity;
          for (double z : Precisions::log1p_extremes(static_cast<double>(std::max(a.lo, Real(-1))), static_cast<double>(a.hi))) {
            const Real value = log1p(z), own = precision.log1p(z);
            if (!std::isnan(value - own)) r.lo = std::min(r.lo, value - own);
            if (!std::isnan(value + own)) r.hi = std::max(r.hi, value + own);
          }
          return r;
        });
      case Op::Pow: return power(e, arg(0), arg(1), precision);
      case Op::Convert: {
        const Value a = arg(0);
        Value out = value_of(e.shape, e.width);
        for (int i = 0; i < 3; ++i) {
          // Only a narrowing rounds; widening is exact.
          out.c[i] = e.width < a.width ? rounded(a[i], f) : a[i];
        }
        return out;
      }
      case Op::Call: {
        Args args;
        args.reserve(e.args.size());
        for (std::size_t i = 0; i < e.args.size(); ++i) args.push_back(arg(i));
        return call(p_.functions[static_cast<std::size_t>(e.index)], args);
      }
      case Op::Equal:
      case Op::Less:
      case Op::Greater:
      case Op::GreaterEqual: return compare(e, arg(0), arg(1));
      case Op::Or: {
        const Truth a = arg(0).truth, b = arg(1).truth;
        return truth({a.exact || b.exact, a.can_be_true || b.can_be_true, a.can_be_false && b.can_be_false});
      }
      case Op::Select: {
        const Truth t = arg(0).truth;
        if (!t.can_be_false) return arg(1);
        if (!t.can_be_true) return arg(2);
        return merged(t.exact ? arg(1) : arg(2), t.exact ? arg(2) : arg(1));
      }
    }
    return value_of(e.shape, e.width, anything(0));
  }

  // x^a for x >= 0 (the specular power's x is max(R.V, 0)): increasing in x
  // for a > 0, monotone in a; the function's own error at both ends.
  Value power(const Expr& e, const Value& x, const Value& a, const Precisions& precision) const {
    const Interval &b = x[0], &alpha = a[0];
    auto at = [](Real base, Real exponent) { return std::pow(std::max(base, Real(0)), exponent); };
    Real lo = at(b.lo, alpha.lo), hi = at(b.hi, alpha.lo);
    if (alpha.hi != alpha.lo) {  // An exponent rounded into the tier: its four corners.
      const Real corners[] = {lo, hi, at(b.lo, alpha.hi), at(b.hi, alpha.hi)};
      lo = *std::min_element(corners, corners + 4);
      hi = *std::max_element(corners, corners + 4);
    }
    auto own_at = [&](Real base) { return precision.pow(static_cast<double>(std::max(base, Real(0))), static_cast<double>(alpha.v)); };
    Real own = std::max(own_at(b.lo), own_at(b.hi));
    // x^a |log x|, in the allowance, peaks inside at x = e^(-1/a).
    if (alpha.v > 0) {
      const Real peak = std::exp(-1 / alpha.v);
      if (b.lo < peak && peak < b.hi) own = std::max(own, Real(own_at(peak)));
    }
    return value_of(Shape::Scalar, e.width, Interval{at(b.v, alpha.v), lo - own, hi + own});
  }

  static Value merged(const Value& taken, const Value& other) {
    Value out = taken;
    for (int i = 0; i < 3; ++i) out.c[i] = hull(taken[i], other[i]);
    return out;
  }

  Value call(const graph::Function& f, const Args& args) {
    switch (f.sensitivity) {
      case graph::Sensitivity::PerOperation: return run(f, args);
      case graph::Sensitivity::Direction: return direction(f, args);
      case graph::Sensitivity::Length: return length(f, args);
    }
    return run(f, args);
  }

  static Args centres(const Args& args) {
    Args out = args;
    for (Value& v : out)
      for (Interval& c : v.c) c = exact(c.v);
    return out;
  }
  static double l1_radius(const Value& v) { return radius(v[0]) + radius(v[1]) + radius(v[2]); }
  static double length_of(const Value& v) { return static_cast<double>(std::hypot(v[0].v, v[1].v, v[2].v)); }

  // v / |v|: the body's own roundings at the exact arguments, then the
  // arguments' errors through the function's sensitivity (graph::Sensitivity).
  Value direction(const graph::Function& f, const Args& args) {
    Value out = run(f, centres(args));
    const double input = l1_radius(args[0]), length = length_of(args[0]);
    if (length == 0 && input == 0) return out;
    // A squared length off by more than a quarter has over- or underflowed
    // (the plain form outside plain_normalize_range): no promise.
    const double rho = args.size() > 1 ? radius(args[1][0]) / args[1][0].v : 0;
    if (rho > 0.25) {
      for (Interval& c : out.c) c = anything(c.v);
      return out;
    }
    // A computed unit vector's components lie within 1 + 16 u of 1 in size.
    const Real largest = 1 + 16 * graph::format_of(f.width).u;
    for (int i = 0; i < 3; ++i) {
      Interval& c = out.c[i];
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
    return out;
  }

  // |v|: the body's own roundings at the exact argument, plus |dv|_1.
  Value length(const graph::Function& f, const Args& args) {
    Value out = run(f, centres(args));
    const double input = l1_radius(args[0]), length = length_of(args[0]);
    // |v| moves by |dv|_1 at most; the body's relative roundings by theirs of that.
    const Real widen = input + (length > 0 ? radius(out.c[0]) * input / length : 0);
    out.c[0] = {out.c[0].v, std::max(out.c[0].lo - widen, Real(0)), out.c[0].hi + widen};
    return out;
  }

  Value run(const graph::Function& f, const Args& args) {
    Env env;
    for (std::size_t i = 0; i < f.parameters.size(); ++i) env.emplace_back(f.parameters[i].name, args[i]);
    std::optional<Value> out = execute(f.body, 0, env);
    if (!out) return value_of(f.shape, f.width, anything(0));
    return *out;
  }

  // Runs body[from, end); a value when it returns. A return whose condition
  // the shader may decide either way runs both ways and keeps the hull: the
  // rest of the function is body[k + 1, end), since lowering puts every
  // ReturnIf at a function's top level (tests/graph checks it).
  std::optional<Value> execute(const std::vector<Statement>& body, std::size_t from, Env& env) {
    for (std::size_t k = from; k < body.size(); ++k) {
      const Statement& s = body[k];
      switch (s.kind) {
        case Statement::Kind::Let: {
          env.emplace_back(s.name, evaluate(s.value, env));
          break;
        }
        case Statement::Kind::Accumulate: accumulate(s, env); break;
        case Statement::Kind::Return: return evaluate(s.value, env);
        case Statement::Kind::ReturnIf: {
          const Truth t = evaluate(s.condition, env).truth;
          if (!t.can_be_true) break;
          const Value returned = evaluate(s.value, env);
          if (!t.can_be_false && !s.shortcut) return returned;
          Env rest_env = env;
          const std::optional<Value> rest = execute(body, k + 1, rest_env);
          if (!rest) return returned;
          if (s.shortcut) {
            // The model is what the rest computes; the shader may return instead.
            if (!t.can_be_false) {
              Value out = returned;
              for (int i = 0; i < 3; ++i) out.c[i].v = (*rest)[i].v;
              return out;
            }
            return merged(*rest, returned);
          }
          return t.exact ? merged(returned, *rest) : merged(*rest, returned);
        }
        case Statement::Kind::Block: {
          const std::size_t depth = env.size();
          if (auto r = execute(s.body, 0, env)) return r;
          keep_outer(env, depth);
          break;
        }
        case Statement::Kind::Loop: {
          const std::size_t lights = s.loop_over == graph::LightRef::Kind::Point ? scene_.point_lights.size()
                                                                                 : scene_.directional_lights.size();
          const std::size_t n = s.loop_bound_in_block ? lights : std::min(s.loop_count, lights);
          for (loop_index_ = 0; loop_index_ < n; ++loop_index_) {
            const std::size_t depth = env.size();
            if (auto r = execute(s.body, 0, env)) return r;
            keep_outer(env, depth);
          }
          break;
        }
        case Statement::Kind::IfFlag:
          if (flag_set(s.flag))
            if (auto r = execute(s.body, 0, env)) return r;
          break;
        case Statement::Kind::Comment: break;
      }
    }
    return std::nullopt;
  }

  // Leaving a block: its own names go, the sums it updated stay.
  static void keep_outer(Env& env, std::size_t depth) { env.resize(depth); }

  void accumulate(const Statement& s, Env& env) {
    const Value term = evaluate(s.value, env);
    for (auto it = env.rbegin(); it != env.rend(); ++it) {
      if (it->first != s.name) continue;
      Value& sum = it->second;
      const FloatFormat& f = graph::format_of(sum.width);
      for (int i = 0; i < 3; ++i) {
        const Interval &a = sum.c[i], &b = term[i];
        const Interval exact_sum{a.v + b.v, a.lo + b.lo, a.hi + b.hi};
        if (!s.compensated) {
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
      sum.compensating = sum.compensating || s.compensated;
      return;
    }
  }

  bool flag_set(std::uint32_t flag) const { return (uber_flags(scene_.material) & flag) != 0; }

  const graph::Program& p_;
  const Scene& scene_;
  const Sample* sample_ = nullptr;
  std::size_t loop_index_ = 0;
};

}  // namespace

std::vector<std::array<double, 3>> error_bounds(const Plan& plan, const Scene& scene,
                                                const std::vector<Sample>& samples) {
  return error_bounds(graph::lower(plan), scene, samples);
}

std::vector<std::array<double, 3>> error_bounds(const graph::Program& program, const Scene& scene,
                                                const std::vector<Sample>& samples) {
  Walker walker(program, scene);
  std::vector<std::array<double, 3>> out;
  out.reserve(samples.size());
  for (const auto& s : samples) out.push_back(walker.at(s));
  return out;
}

}  // namespace phongc
