#include "bound/bound.h"

#include "common/float_format.h"
#include "scene/ambient.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phongc {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A floating-point format's unit roundoff u (half an ULP, relative), its
// smallest normal, below which lavapipe may flush to zero, and its largest
// finite number: common/float_format.h.
using Format = FloatFormat;

// A value computed exactly (in double, at the held inputs) and a bound on how
// far the shader's value may be from it.
struct Approx {
  double v = 0;
  double e = 0;
};
using Vec = std::array<Approx, 3>;

// A result exactly 0 from exact operands is exact (x - x); any other may also
// be flushed from below the smallest normal.
Approx rounded(double v, double e, const Format& f) {
  if (v == 0 && e == 0) return {0, 0};
  if (std::isnan(e)) e = kInfinity;  // 0 * inf: an operand with no promise gives none.
  return {v, e + f.u * std::abs(v) + f.min_normal};
}
Approx add(Approx a, Approx b, const Format& f) { return rounded(a.v + b.v, a.e + b.e, f); }
Approx sub(Approx a, Approx b, const Format& f) { return rounded(a.v - b.v, a.e + b.e, f); }
Approx mul(Approx a, Approx b, const Format& f) {
  return rounded(a.v * b.v, std::abs(a.v) * b.e + std::abs(b.v) * a.e + a.e * b.e, f);
}
// 2.5 ULP: 5 u relative.
Approx div(Approx a, Approx b, const Format& f) {
  const double q = a.v / b.v;
  if (std::abs(b.v) <= b.e) return {q, kInfinity};
  return {q, (a.e + std::abs(q) * b.e) / (std::abs(b.v) - b.e) + 5 * f.u * std::abs(q) + f.min_normal};
}
Approx max0(Approx a) { return {std::max(a.v, 0.0), a.e}; }
Approx dot(const Vec& a, const Vec& b, const Format& f) {
  Approx s = mul(a[0], b[0], f);
  s = add(s, mul(a[1], b[1], f), f);
  return add(s, mul(a[2], b[2], f), f);
}
// Converting to `to` rounds only into binary16, narrower than every other
// format a shader holds; widening is exact.
Approx convert(Approx a, const Format& to) { return to == kBinary16 ? rounded(a.v, a.e, to) : a; }
Vec sub(const Vec& a, const Vec& b, const Format& f) {
  return {sub(a[0], b[0], f), sub(a[1], b[1], f), sub(a[2], b[2], f)};
}
Vec exact(const std::array<double, 3>& v) { return {Approx{v[0], 0}, Approx{v[1], 0}, Approx{v[2], 0}}; }
Vec exact(const std::array<float, 3>& v) { return exact(std::array<double, 3>{v[0], v[1], v[2]}); }

// x^a's error from x's: exact, by monotonicity, for x >= 0. The shader's x
// is a dot product of two computed unit vectors, at most `x_max`.
double power_input_error(Approx x, double a, double x_max) {
  const double hi = std::pow(std::min(x.v + x.e, x_max), a), lo = std::pow(std::max(x.v - x.e, 0.0), a);
  return std::max(hi - std::pow(x.v, a), std::pow(x.v, a) - lo);
}

class Bounds {
 public:
  Bounds(const Plan& plan, const Scene& scene)
      : plan_(plan),
        scene_(scene),
        geometry_(format_of(plan.precision)),
        position_(constants_format_of(plan.precision)),
        sums_(position_) {}

  std::array<double, 3> at(const Sample& s) const {
    const Vec p = exact(s.position);
    const Material& m = scene_.material;
    Vec I;
    const Rgb a = total_ambient(scene_);
    for (int c = 0; c < 3; ++c) I[c] = constant(m.ambient.value[c] * a[c] * folded(c));
    const Vec N = normalize(exact(s.normal));
    const bool oriented = N[0].v != 0 || N[1].v != 0 || N[2].v != 0 || N[0].e > 0;
    if (oriented) {
      const Vec V = normalize(sub(exact(scene_.camera), p, position_));
      for (const auto& l : scene_.directional_lights) {
        const std::array<double, 3> minus{-l.direction[0], -l.direction[1], -l.direction[2]};
        // A baked S is the double unit vector rounded once; a run-time one is normalised in the shader.
        Vec S = plan_.runtime_directional ? normalize(exact(minus)) : rounded_unit(minus);
        add_light(I, S, N, V, l.diffuse, l.specular, std::nullopt);
      }
      for (const auto& l : scene_.point_lights) {
        const Vec d = sub(exact(l.position), p, position_);
        Approx r2 = dot(d, d, position_);
        // Overflowing to inf in the plain form gives 1/inf = 0 where 1/r^2 is
        // below 2^-128: an absolute error under that times the constant.
        if (r2.v > position_.max && !plan_.stable_attenuation) r2 = {r2.v, 0};
        add_light(I, normalize(d), N, V, l.diffuse, l.specular, r2);
      }
    }
    std::array<double, 3> out{};
    for (int c = 0; c < 3; ++c) {
      Approx x = I[c];
      if (texel_or_uniform_colour()) x = mul(x, Approx{colour(c, s), 0}, sums_);
      out[c] = x.e;
    }
    return out;
  }

 private:
  // C where the plan folds it into the constants, else 1.
  // The held scene's C where the plan folds it into the constants, else 1.
  double folded(int c) const {
    return plan_.color_source == ColorSource::Folded ? std::get<Rgb>(scene_.material.color)[c] : 1.0;
  }
  // The shader multiplies I by a texel or a run-time colour at the end.
  bool texel_or_uniform_colour() const {
    const ColorSource source = plan_.color_source;
    return source == ColorSource::Texture || source == ColorSource::Uniform ||
           (source == ColorSource::Flagged && !scene_.material.any_rgb());
  }
  double colour(int c, const Sample& s) const {
    return scene_.material.textured() ? s.color[c] : std::get<Rgb>(scene_.material.color)[c];
  }
  // A product of held values folded in double and rounded once, against the
  // reference's product of the separately held factors: 4 u apart at most.
  Approx constant(double v) const { return {v, 4 * sums_.u * std::abs(v)}; }

  Vec rounded_unit(const std::array<double, 3>& v) const {
    const double length = std::hypot(v[0], v[1], v[2]);
    Vec out;
    for (int c = 0; c < 3; ++c) out[c] = rounded(v[c] / length, 0, geometry_);
    return out;
  }

  // phongc_normalize, scaled or plain, into the geometry format.
  Vec normalize(const Vec& v) const {
    const double length = std::hypot(v[0].v, v[1].v, v[2].v);
    const double input = v[0].e + v[1].e + v[2].e;
    if (length == 0 && input == 0) return exact(std::array<double, 3>{0, 0, 0});
    // Within its own error of zero, the direction is anything: unit vectors differ by at most 2.
    if (length <= 2 * input) return {Approx{0, 2}, Approx{0, 2}, Approx{0, 2}};
    Vec unit;
    for (int c = 0; c < 3; ++c) unit[c] = {v[c].v / length, input / length};
    double rounding;
    if (plan_.normalizes_plainly()) {
      // Outside plain_normalize_range the dot over- or underflows, or its
      // products flush to zero by more than a few u of l2 (3 min_normal / l2):
      // no promise there, for a plan asked to be plain (a proved one never is).
      const double l2 = length * length;
      const SquaredLengthRange safe = plain_normalize_range(plan_.precision);
      if (l2 > safe.high || l2 < safe.low) return {Approx{0, kInfinity}, Approx{0, kInfinity}, Approx{0, kInfinity}};
      // dot (3 u, and inside the range under 5/4 u more from a flush to zero;
      // both halved by the root), inversesqrt (4 u), multiply (u): 7.1 u,
      // taken as 8 u; conversion.
      rounding = 8 * position_.u + geometry_.u;
    } else {
      // v / m (5 u), conversion, dot(u, u) (3 u of at most 3), inversesqrt (4 u), multiply (u).
      rounding = 5 * position_.u + geometry_.u + 3 * 3 * geometry_.u + 4 * geometry_.u + geometry_.u;
    }
    // Every rounding above is relative: of a component (v / m, the conversion,
    // the last multiply) or of a factor common to all three (the dot, the
    // inversesqrt). So each component errs by `rounding` of its own size,
    // which a direction near an axis (an ordinary normal) makes far smaller
    // than `rounding` absolute in its other components.
    for (int c = 0; c < 3; ++c) unit[c].e += rounding * std::abs(unit[c].v) + geometry_.min_normal;
    return unit;
  }

  Approx specular_factor(const Vec& S, const Vec& N, Approx SN, const Vec& V) const {
    const Format& f = geometry_;
    const Approx two_sn = mul(Approx{2, 0}, SN, f);
    Vec R;
    for (int c = 0; c < 3; ++c) R[c] = sub(mul(two_sn, N[c], f), S[c], f);
    const Approx x = max0(dot(R, V, f));
    // |R| and |V| are 1 within the normalisation's rounding (16 u): x <= (1 + 16 u)^2.
    const double x_max = (1 + 16 * f.u) * (1 + 16 * f.u);
    const double alpha = scene_.material.shininess;  // As the tier holds it (as_held_by).
    switch (plan_.specular_power) {
      case SpecularPower::One: return {1, 0};
      case SpecularPower::Linear: return {x.v, std::min(x.e, x_max)};
      case SpecularPower::Chain: {
        const auto n = static_cast<double>(alpha);
        const double E = chain_cutoff_exponent(plan_.precision);
        const double r = std::pow(x.v, n);
        // Each squaring doubles the relative rounding: about n u in all; below
        // the threshold the chain returns 0, off by under 2^-E.
        return {r, power_input_error(x, n, x_max) + n * f.u * r + std::exp2(-E) + f.min_normal};
      }
      case SpecularPower::Pow:
      case SpecularPower::Uniform: {
        if (alpha == 0) return {1, 0};
        const double r = std::pow(x.v, alpha);
        return {r, power_input_error(x, alpha, x_max) + pow_error(x.v, alpha, r)};
      }
      case SpecularPower::Stable: {
        // h = |D|^2 / 2 with D = R - V; for the exact unit vectors that is
        // 1 - R.V. The shader's D is the exact one plus an error dD (the
        // vectors' errors and the subtraction's rounding), so its
        // |D + dD|^2 / 2 - |D|^2 / 2 = D.dD + |dD|^2 / 2: the vectors' errors
        // enter scaled by |D| = sqrt(2h), which is small just where alpha
        // magnifies them (x = R.V instead carries them whole). Then dot(D, D)
        // rounds (3 u of |D|^2 = 2h) and the half is exact.
        const double r = std::pow(x.v, alpha);
        const Approx through_h{x.v, h_error(sub(R, V, f), f)};
        if (x.v == 0) return {0, power_input_error(through_h, alpha, x_max)};
        const double y = alpha * std::log1p(-(1 - x.v));
        // log1p: the series below |z| = 1/16 (a few u relative), else log(u) z /
        // (u - 1) with log's absolute error; then exp's.
        const double z = x.v - 1;
        // fp64's phongc_log64 of u = 1 + z is relative to its result (m - 1
        // is exact, the series and its sum round a few times), and so is
        // Goldberg's correction: 8 u of log1p(z), not 8 u absolute, which near
        // the highlight (|z| ~ 1/alpha) was alpha times too wide.
        const double log_error = plan_.precision == Precision::Fp64 ? 8 * f.u * std::abs(std::log1p(z))
                                 : std::abs(z) < 0.0625         ? 12 * f.u * std::abs(std::log1p(z))
                                                                : log_absolute_error(x.v);
        const double e_y = alpha * (log_error + 4 * f.u * std::abs(1 - x.v));
        return {r, power_input_error(through_h, alpha, x_max) + r * (e_y + exp_error(y))};
      }
    }
    return {0, kInfinity};
  }

  // The error of h = dot(D, D) / 2, D computed (its components' errors
  // bounded by their e), against |D|^2 / 2 at the exact values.
  static double h_error(const Vec& D, const Format& f) {
    double length2 = 0, error2 = 0;
    for (const Approx& c : D) {
      length2 += c.v * c.v;
      error2 += c.e * c.e;
    }
    const double length = std::sqrt(length2), error = std::sqrt(error2);
    return length * error + error2 / 2 + 3 * f.u * length2 + f.min_normal;
  }

  double log_absolute_error(double x) const {
    // log2: 3 ULP outside [0.5, 2], 2^-21 (fp16: 2^-7) absolute inside; in natural log, times ln 2.
    const double inside = plan_.precision == Precision::Fp16 ? 0x1p-7 : 0x1p-21;
    if (x >= 0.5 && x <= 2) return inside * std::log(2.0);
    return 6 * geometry_.u * std::abs(std::log(x));
  }
  // exp2(y) and exp(y): (3 + 2|y|) ULP, fp16 (1 + 2|y|); relative, as a multiple of the result.
  double exp_error(double y) const {
    if (plan_.precision == Precision::Fp64) return 8 * geometry_.u;
    const double ulps = (plan_.precision == Precision::Fp16 ? 1 : 3) + 2 * std::abs(y / std::log(2.0));
    return 2 * ulps * geometry_.u;
  }
  // pow = exp2(alpha log2 x): the function's own error at x, relative to r.
  double pow_error(double x, double alpha, double r) const {
    if (x == 0) return 0;
    const double y = alpha * std::log(x);
    const double e_log = plan_.precision == Precision::Fp64 ? 8 * geometry_.u * (1 + std::abs(std::log(x)))
                                                            : log_absolute_error(x);
    return r * (alpha * e_log + geometry_.u * std::abs(y) + exp_error(y)) + geometry_.min_normal;
  }

  void add_light(Vec& I, const Vec& S, const Vec& N, const Vec& V, const Rgb& diffuse, const Rgb& specular,
                 std::optional<Approx> r2) const {
    const Material& m = scene_.material;
    const Approx SN = dot(S, N, geometry_);
    const Approx d_factor = convert(max0(SN), sums_);
    const Approx s_factor = specular_factor(S, N, SN, V);
    for (int c = 0; c < 3; ++c) {
      Approx lit = mul(d_factor, constant(m.diffuse.value[c] * diffuse[c] * folded(c)), sums_);
      if (m.specular.value[c] * specular[c] != 0)
        lit = add(lit, mul(s_factor, constant(m.specular.value[c] * specular[c] * folded(c)), sums_), sums_);
      if (r2 && plan_.stable_attenuation) {
        // r = m sqrt(dot(u, u)): its inputs' error (half of r^2's, relative) and
        // the division, dot, sqrt and multiply (about 10 u); then two divisions.
        const double r = std::sqrt(r2->v);
        if (r > 1) {
          const Approx length{r, r2->e / (2 * r) + 10 * position_.u * r};
          lit = div(div(lit, length, sums_), length, sums_);
        }
      } else if (r2) {
        lit = div(lit, Approx{std::max(r2->v, 1.0), r2->v > 1 ? r2->e : 0}, sums_);
      }
      // Plain sums round at every partial sum; compensated ones carry about 2 u of the total.
      I[c] = plan_.sum == SumForm::Compensated ? Approx{I[c].v + lit.v, I[c].e + lit.e + 2 * sums_.u * std::abs(lit.v)}
                                               : add(I[c], lit, sums_);
    }
  }

  const Plan& plan_;
  const Scene& scene_;
  const Format geometry_;
  const Format position_;
  const Format sums_;
};

}  // namespace

std::vector<std::array<double, 3>> error_bounds(const Plan& plan, const Scene& scene,
                                                const std::vector<Sample>& samples) {
  const Bounds bounds(plan, scene);
  std::vector<std::array<double, 3>> out;
  out.reserve(samples.size());
  for (const auto& s : samples) out.push_back(bounds.at(s));
  return out;
}

}  // namespace phongc
