#include "graph/lower.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <type_traits>

namespace phongc::graph {
namespace {

// Appends expressions to a program; each method is one operation, its width
// and shape following GLSL's rules for its operands.
Expr node(Op op, Width width, Shape shape) {
  Expr e;
  e.op = op;
  e.width = width;
  e.shape = shape;
  return e;
}

class Builder {
 public:
  explicit Builder(Program& program) : p_(program) {}

  ExprId literal(double number, Width width, Shape shape = Shape::Scalar) {
    Expr e = node(Op::Literal, width, shape);
    e.number = number;
    return add(std::move(e));
  }
  ExprId parameter(const Parameter& parameter) {
    return named(Op::Parameter, parameter.name, parameter.width, parameter.shape);
  }
  // The value a Let named: its width and shape are the Let's.
  ExprId variable(const std::string& name, ExprId value) {
    return named(Op::Variable, name, p_.at(value).width, p_.at(value).shape);
  }
  ExprId scene(const SceneValueRef& ref, Width width, Shape shape) {
    Expr e = node(Op::SceneValue, width, shape);
    e.scene = ref;
    return add(std::move(e));
  }
  ExprId binary(Op op, ExprId a, ExprId b) {
    const Expr &x = p_.at(a), &y = p_.at(b);
    const Shape shape = x.shape == Shape::Vec3 || y.shape == Shape::Vec3 ? Shape::Vec3 : Shape::Scalar;
    return make(op, wider(x.width, y.width), shape, {a, b});
  }
  ExprId add(ExprId a, ExprId b) { return binary(Op::Add, a, b); }
  ExprId sub(ExprId a, ExprId b) { return binary(Op::Sub, a, b); }
  ExprId mul(ExprId a, ExprId b) { return binary(Op::Mul, a, b); }
  ExprId div(ExprId a, ExprId b) { return binary(Op::Div, a, b); }
  ExprId max(ExprId a, ExprId b) { return binary(Op::Max, a, b); }
  ExprId dot(ExprId a, ExprId b) { return make(Op::Dot, wider(width(a), width(b)), Shape::Scalar, {a, b}); }
  ExprId unary(Op op, ExprId a) { return make(op, width(a), p_.at(a).shape, {a}); }
  ExprId component(ExprId v, int index) {
    const ExprId id = make(Op::Component, width(v), Shape::Scalar, {v});
    p_.exprs[id].index = index;
    return id;
  }
  ExprId pow(ExprId x, ExprId alpha) { return make(Op::Pow, wider(width(x), width(alpha)), Shape::Scalar, {x, alpha}); }
  ExprId convert(ExprId a, Width to, Shape shape) { return make(Op::Convert, to, shape, {a}); }
  ExprId compare(Op op, ExprId a, ExprId b) { return make(op, wider(width(a), width(b)), Shape::Bool, {a, b}); }
  ExprId select(ExprId condition, ExprId a, ExprId b) {
    return make(Op::Select, wider(width(a), width(b)), p_.at(a).shape, {condition, a, b});
  }
  ExprId call(int function, std::vector<ExprId> args) {
    const Function& f = p_.functions[static_cast<std::size_t>(function)];
    const ExprId id = make(Op::Call, f.width, f.shape, std::move(args));
    p_.exprs[id].index = function;
    return id;
  }
  // a * b * c ..., multiplied left to right as GLSL parses it.
  ExprId product(const std::vector<ExprId>& factors) {
    ExprId out = factors.front();
    for (std::size_t i = 1; i < factors.size(); ++i) out = mul(out, factors[i]);
    return out;
  }
  // max(max(|v.x|, |v.y|), |v.z|).
  ExprId largest_magnitude(ExprId v) {
    auto magnitude = [&](int c) { return unary(Op::Abs, component(v, c)); };
    return max(max(magnitude(0), magnitude(1)), magnitude(2));
  }
  Width width(ExprId id) const { return p_.at(id).width; }

 private:
  ExprId add(Expr e) {
    p_.exprs.push_back(std::move(e));
    return static_cast<ExprId>(p_.exprs.size() - 1);
  }
  ExprId make(Op op, Width width, Shape shape, std::vector<ExprId> args) {
    Expr e = node(op, width, shape);
    e.args = std::move(args);
    return add(std::move(e));
  }
  ExprId named(Op op, const std::string& name, Width width, Shape shape) {
    Expr e = node(op, width, shape);
    e.name = name;
    return add(std::move(e));
  }

  Program& p_;
};

// A statement of `kind`; its builders below set the rest.
Statement statement(Statement::Kind kind, Owner owner = {}) {
  Statement s;
  s.kind = kind;
  s.owner = std::move(owner);
  return s;
}
Statement let(const std::string& name, ExprId value, Owner owner = {}) {
  Statement s = statement(Statement::Kind::Let, std::move(owner));
  s.name = name;
  s.value = value;
  return s;
}
Statement give_back(ExprId value, Owner owner = {}) {
  Statement s = statement(Statement::Kind::Return, std::move(owner));
  s.value = value;
  return s;
}
Statement return_if(ExprId condition, ExprId value, bool shortcut, Owner owner = {}) {
  Statement s = statement(Statement::Kind::ReturnIf, std::move(owner));
  s.condition = condition;
  s.value = value;
  s.shortcut = shortcut;
  return s;
}
Statement comment(std::string text) {
  Statement s = statement(Statement::Kind::Comment);
  s.text = std::move(text);
  return s;
}

// Whether `name` is read (or summed into) by an expression of body[from, end)
// or of a statement nested in it, before it is named again at that level.
bool reads(const Program& p, const std::vector<Statement>& body, std::size_t from, const std::string& name) {
  auto named = [&](const Expr& e) { return (e.op == Op::Variable || e.op == Op::Parameter) && e.name == name; };
  for (std::size_t k = from; k < body.size(); ++k) {
    const Statement& s = body[k];
    if (s.kind == Statement::Kind::Let && s.name == name) return false;
    // Kahan's sum into `sum` updates its compensation `sum` + "c" too.
    if (s.kind == Statement::Kind::Accumulate && (s.name == name || (s.compensated && s.name + "c" == name)))
      return true;
    for (ExprId r : roots(s))
      if (any_under(p, r, named)) return true;
    if (reads(p, s.body, 0, name)) return true;
  }
  return false;
}

// The width of one of common/float_format.h's formats: the tier -> format
// facts stay there.
Width width_of(const FloatFormat& f) {
  return f == kBinary16 ? Width::Binary16 : f == kBinary64 ? Width::Binary64 : Width::Binary32;
}

class Lowering {
 public:
  explicit Lowering(const Plan& plan)
      : plan_(plan),
        b_(program_),
        geometry_(width_of(format_of(plan.precision))),
        position_(width_of(constants_format_of(plan.precision))),
        power_(plan.specular_in_binary32 ? Width::Binary32 : geometry_),
        sums_(position_),
        sum_shape_(plan.scalar ? Shape::Scalar : Shape::Vec3) {}

  Program run() {
    normalize_functions();
    if (plan_.stable_attenuation) length_ = add_function(length_function());
    program_.utilities = program_.functions.size();
    if (plan_.specular_power != SpecularPower::One) specular_ = add_function(specular_function());
    program_.illumination = add_function(illumination_function());
    program_.lighting = add_function(lighting_function());
    for (Function& f : program_.functions) drop_unread_lets(f.body);
    return std::move(program_);
  }

 private:
  // A value nothing reads is not computed: a point light's r^2 where the
  // attenuation divides by r twice and S is normalised from d itself.
  // Last to first, so that a value read only by an unread one goes too.
  void drop_unread_lets(std::vector<Statement>& body) const {
    for (std::size_t k = body.size(); k-- > 0;) {
      drop_unread_lets(body[k].body);
      if (body[k].kind == Statement::Kind::Let && !reads(program_, body, k + 1, body[k].name))
        body.erase(body.begin() + static_cast<std::ptrdiff_t>(k));
    }
  }

  int add_function(Function f) {
    program_.functions.push_back(std::move(f));
    return static_cast<int>(program_.functions.size() - 1);
  }
  // A function's head; each body is built against the functions already added.
  Function signature(std::string name, Width width, Shape shape, std::vector<Parameter> parameters) const {
    Function f;
    f.name = std::move(name);
    f.width = width;
    f.shape = shape;
    f.parameters = std::move(parameters);
    return f;
  }
  ExprId zero_vector() { return b_.literal(0, geometry_, Shape::Vec3); }

  void normalize_functions() {
    const Parameter v{"v", position_, Shape::Vec3};
    if (!plan_.normalizes_plainly()) {
      Function f = signature("phongc_normalize", geometry_, Shape::Vec3, {v});
      f.comment =
          "The unit vector along v, or the zero vector when v is zero. Dividing by the\n"
          "largest component first keeps dot(u, u) in [1, 3]: no underflow or\n"
          "overflow for any finite v, in any precision.";
      f.sensitivity = Sensitivity::Direction;
      const ExprId vv = b_.parameter(v);
      const ExprId m = b_.largest_magnitude(vv);
      f.body.push_back(let("m", m));
      const ExprId mv = b_.variable("m", m);
      f.body.push_back(return_if(b_.compare(Op::Equal, mv, b_.literal(0, position_)), zero_vector(), false));
      const ExprId u = b_.convert(b_.div(vv, mv), geometry_, Shape::Vec3);
      f.body.push_back(let("u", u));
      const ExprId uv = b_.variable("u", u);
      f.body.push_back(give_back(b_.mul(uv, b_.unary(Op::InverseSqrt, b_.dot(uv, uv)))));
      normalize_ = add_function(std::move(f));
      return;
    }
    const Parameter l2{"l2", position_, Shape::Scalar};
    Function direction = signature("phongc_direction", geometry_, Shape::Vec3, {v, l2});
    const SquaredLengthRange range = plain_normalize_range(plan_.precision);
    direction.comment =
        "The unit vector along v, or the zero vector when v is zero, from\n"
        "l2 = dot(v, v). " +
        (plan_.plain_lengths_in_range
             ? fmt::format("The analysis proved every l2 here 0 or inside\n"
                           "[{}, {}] (analyse/plan.h plain_normalize_range): no\n"
                           "overflow, no underflow that matters, so no scaling.",
                           range.low, range.high)
             : std::string("The plain form, as asked: l2 overflows or\nunderflows for extreme lengths."));
    direction.sensitivity = Sensitivity::Direction;
    const ExprId vv = b_.parameter(v), l2v = b_.parameter(l2);
    direction.body.push_back(return_if(b_.compare(Op::Equal, l2v, b_.literal(0, position_)), zero_vector(), false));
    direction.body.push_back(give_back(b_.convert(b_.mul(vv, b_.unary(Op::InverseSqrt, l2v)), geometry_, Shape::Vec3)));
    direction_ = add_function(std::move(direction));

    Function normalize = signature("phongc_normalize", geometry_, Shape::Vec3, {v});
    normalize.sensitivity = Sensitivity::Direction;
    const ExprId nv = b_.parameter(v);
    normalize.body.push_back(give_back(b_.call(direction_, {nv, b_.dot(nv, nv)})));
    normalize_ = add_function(std::move(normalize));
  }

  Function length_function() {
    const Parameter v{"v", position_, Shape::Vec3};
    Function f = signature("phongc_length", position_, Shape::Scalar, {v});
    f.comment = "|v| without overflow: the largest component times the length of v scaled by it.";
    f.sensitivity = Sensitivity::Length;
    const ExprId vv = b_.parameter(v);
    const ExprId m = b_.largest_magnitude(vv);
    f.body.push_back(let("m", m));
    const ExprId mv = b_.variable("m", m);
    const ExprId zero = b_.literal(0, position_);
    f.body.push_back(return_if(b_.compare(Op::Equal, mv, zero), b_.literal(0, position_), false));
    const ExprId u = b_.div(vv, mv);
    f.body.push_back(let("u", u));
    const ExprId uv = b_.variable("u", u);
    f.body.push_back(give_back(b_.mul(mv, b_.unary(Op::Sqrt, b_.dot(uv, uv)))));
    return f;
  }

  // The exponent as the tier holds it: a literal in the geometry's width
  // (fp16's half even where the power is computed in binary32).
  ExprId shininess(bool baked) {
    SceneValueRef ref;
    ref.quantity = Quantity::Shininess;
    ref.baked = baked;
    ref.value = {plan_.shininess, plan_.shininess, plan_.shininess};
    return b_.scene(ref, baked ? geometry_ : Width::Binary32, Shape::Scalar);
  }

  Function specular_function() {
    const Parameter S{"S", geometry_, Shape::Vec3}, N{"N", geometry_, Shape::Vec3}, SN{"SN", geometry_, Shape::Scalar},
        V{"V", geometry_, Shape::Vec3};
    Function f = signature("phongc_specular", power_, Shape::Scalar, {S, N, SN, V});
    f.comment = plan_.specular_in_binary32
                    ? "max(R.V, 0)^shininess, R being S mirrored about N: in float from the half\n"
                      "vectors, where R.V's cancellation near the highlight costs half most."
                    : "max(R.V, 0)^shininess, R being S mirrored about N.";
    // Each half vector widened once, exactly, where the factor is computed in binary32.
    auto in_power_width = [&](const Parameter& p) {
      const ExprId value = b_.parameter(p);
      return power_ == geometry_ ? value : b_.convert(value, power_, p.shape);
    };
    const ExprId s = in_power_width(S), n = in_power_width(N), sn = in_power_width(SN), v = in_power_width(V);
    const ExprId R = b_.sub(b_.mul(b_.mul(b_.literal(2, power_), sn), n), s);
    f.body.push_back(let("R", R));
    const ExprId r = b_.variable("R", R);
    const ExprId x_is = b_.max(b_.dot(r, v), b_.literal(0, power_));
    f.body.push_back(let("x", x_is));
    const ExprId x = b_.variable("x", x_is);
    power(f.body, x, r, v);
    return f;
  }

  // The specular power's statements, after `x = max(dot(R, V), 0)`.
  void power(std::vector<Statement>& body, ExprId x, ExprId R, ExprId V) {
    const ExprId zero = b_.literal(0, power_), one = b_.literal(1, power_);
    switch (plan_.specular_power) {
      case SpecularPower::One: return;
      case SpecularPower::Linear: body.push_back(give_back(x)); return;
      case SpecularPower::Pow: body.push_back(give_back(b_.pow(x, shininess(true)))); return;
      case SpecularPower::Uniform: {
        // pow(0, 0) is undefined in Vulkan (lavapipe returns 0); the model says 1.
        const ExprId alpha = shininess(false);
        const ExprId is_zero = b_.compare(Op::Equal, alpha, b_.literal(0, Width::Binary32));
        body.push_back(give_back(b_.select(is_zero, one, b_.pow(x, b_.convert(alpha, geometry_, Shape::Scalar)))));
        return;
      }
      case SpecularPower::Chain: chain(body, x, static_cast<unsigned long>(plan_.shininess)); return;
      case SpecularPower::Stable: {
        // 1 - R.V = |R - V|^2 / 2 for unit R and V: exact where R.V is near 1,
        // where 1 - x itself would cancel. x = 0 also covers a zero R (the
        // light on the point) or V (the camera on it), where h would lie.
        const ExprId D = b_.sub(R, V);
        body.push_back(let("D", D));
        const ExprId d = b_.variable("D", D);
        const ExprId h = b_.mul(b_.literal(0.5, power_), b_.dot(d, d));
        body.push_back(let("h", h));
        const ExprId hv = b_.variable("h", h);
        body.push_back(return_if(
            b_.compare(Op::Or, b_.compare(Op::Equal, x, zero), b_.compare(Op::GreaterEqual, hv, one)), zero, false));
        body.push_back(
            give_back(b_.unary(Op::Exp, b_.mul(shininess(true), b_.unary(Op::Log1p, b_.unary(Op::Negate, hv))))));
        return;
      }
    }
  }

  // x^n by repeated squaring: x2 = x*x, x4 = x2*x2, ..., then the product of
  // the powers whose bits are set in n. Below x = 2^(-E/n) the result is
  // under 2^-E, far below the tier's resolution, and returned as 0: the chain
  // would otherwise run through subnormals, which cost a microcode assist each
  // on x86 where flush-to-zero is off (lavapipe's compute threads: measured 2x
  // slower). E is chain_cutoff_exponent (analyse/plan.h).
  void chain(std::vector<Statement>& body, ExprId x, unsigned long n) {
    const double e = chain_cutoff_exponent(plan_.precision);
    const ExprId cutoff = b_.literal(std::exp2(-e / static_cast<double>(n)), power_);
    body.push_back(return_if(b_.compare(Op::Less, x, cutoff), b_.literal(0, power_), true));
    std::vector<ExprId> factors;
    ExprId power = x;
    for (unsigned long bit = 1; bit <= n; bit <<= 1) {
      if (bit > 1) {
        const std::string next = fmt::format("x{}", bit);
        const ExprId squared = b_.mul(power, power);
        body.push_back(let(next, squared));
        power = b_.variable(next, squared);
      }
      if (n & bit) factors.push_back(power);
    }
    body.push_back(give_back(b_.product({factors.rbegin(), factors.rend()})));
  }

  // A baked loop's constant of each light, in the loop's order: a light's
  // term constant, or its direction or position.
  struct Elements {
    std::string array;
    std::vector<std::array<double, 3>> values;
  };

  std::array<double, 3> held_constant(const Rgb& c) const {
    return plan_.scalar ? std::array<double, 3>{c[0], c[0], c[0]} : c;
  }

  // The term's baked constant times its run-time factors, left to right;
  // `each`: a baked loop's constants, one a light.
  std::vector<ExprId> term_factors(const Term& t, Field field, const LightRef& light, const Elements* each = nullptr) {
    std::vector<ExprId> factors;
    const bool unit = t.constant == Rgb{1, 1, 1};
    if (!unit || (!t.times_material && !t.times_light)) {  // A baked light's term (`each`) always is.
      SceneValueRef ref;
      ref.quantity = Quantity::Folded;
      ref.field = field;
      ref.light = light;
      ref.baked = true;
      ref.value = held_constant(t.constant);
      if (each) {
        ref.array = each->array;
        ref.elements = each->values;
      }
      ref.folds_material = !t.times_material;
      ref.folds_light = !t.times_light;
      ref.folds_color = plan_.color_source == ColorSource::Folded;
      factors.push_back(b_.scene(ref, sums_, sum_shape_));
    }
    // The block holds fp32; fp64 widens each value before multiplying, so no
    // product is rounded to fp32.
    auto from_block = [&](Quantity q) {
      SceneValueRef ref;
      ref.quantity = q;
      ref.field = field;
      ref.light = q == Quantity::Intensity ? light : LightRef{};
      const ExprId value = b_.scene(ref, Width::Binary32, Shape::Vec3);
      return sums_ == Width::Binary64 ? b_.convert(value, Width::Binary64, Shape::Vec3) : value;
    };
    if (t.times_material) factors.push_back(from_block(Quantity::Material));
    if (t.times_light) factors.push_back(from_block(Quantity::Intensity));
    return factors;
  }
  ExprId term(const Term& t, Field field, const LightRef& light) { return b_.product(term_factors(t, field, light)); }

  ExprId zero_sum() { return b_.literal(0, sums_, sum_shape_); }

  // I += value, or Kahan's sum.
  Statement accumulate(const std::string& name, ExprId value, Owner owner, bool compensated) {
    Statement s = statement(Statement::Kind::Accumulate, std::move(owner));
    s.name = name;
    s.value = value;
    s.compensated = compensated;
    return s;
  }
  // The uber-shader computes specular terms only where the flags say so.
  Statement guarded(Statement s) {
    if (!plan_.specular_flagged) return s;
    Statement guard = statement(Statement::Kind::IfFlag, s.owner);
    guard.flag = kFlagSpecular;
    guard.body.push_back(std::move(s));
    return guard;
  }

  struct LightTerms {
    const std::optional<Term>& diffuse;
    const std::optional<Term>& specular;
    // A baked loop's: each term's constants, one a light.
    const Elements* diffuse_each = nullptr;
    const Elements* specular_each = nullptr;
  };

  // The diffuse and specular terms of one light into `target` (I, or a point light's lit).
  void terms(std::vector<Statement>& body, const LightTerms& t, const LightRef& light, ExprId S, ExprId SN,
             const std::string& label, const std::string& target, bool compensated) {
    if (t.diffuse) {
      std::vector<ExprId> factors{b_.max(SN, b_.literal(0, geometry_))};
      for (ExprId f : term_factors(*t.diffuse, Field::Diffuse, light, t.diffuse_each)) factors.push_back(f);
      body.push_back(accumulate(target, b_.product(factors), {label, "diffuse"}, compensated));
    }
    if (t.specular) {
      std::vector<ExprId> factors;
      if (plan_.specular_power != SpecularPower::One) factors.push_back(b_.call(specular_, {S, n_, SN, v_}));
      for (ExprId f : term_factors(*t.specular, Field::Specular, light, t.specular_each)) factors.push_back(f);
      body.push_back(guarded(accumulate(target, b_.product(factors), {label, "specular"}, compensated)));
    }
  }

  std::vector<Statement> directional(ExprId to_light, bool baked, const LightTerms& t, const LightRef& light,
                                     const std::string& label) {
    std::vector<Statement> body;
    Statement s = let("S", to_light, {label, "direction"});
    s.constant = baked;
    body.push_back(std::move(s));
    const ExprId S = b_.variable("S", to_light);
    const ExprId SN = b_.dot(S, n_);
    body.push_back(let("SN", SN, {label, "direction"}));
    terms(body, t, light, S, b_.variable("SN", SN), label, "I", compensated());
    return body;
  }

  std::vector<Statement> point(ExprId light_position, const LightTerms& t, const LightRef& light,
                               const std::string& label) {
    std::vector<Statement> body;
    const ExprId d = b_.sub(light_position, position_param_);
    body.push_back(let("d", d, {label, "direction"}));
    const ExprId dv = b_.variable("d", d);
    const ExprId r2 = b_.dot(dv, dv);
    body.push_back(let("r2", r2, {label, "attenuation"}));
    const ExprId r2v = b_.variable("r2", r2);
    // A point light's r^2 = dot(d, d) once: the plain form normalises d from it too.
    const ExprId S = plan_.normalizes_plainly() ? b_.call(direction_, {dv, r2v}) : b_.call(normalize_, {dv});
    body.push_back(let("S", S, {label, "direction"}));
    const ExprId Sv = b_.variable("S", S);
    const ExprId SN = b_.dot(Sv, n_);
    body.push_back(let("SN", SN, {label, "direction"}));
    const ExprId zero = zero_sum();
    body.push_back(let("lit", zero, {label, "attenuation"}));
    terms(body, t, light, Sv, b_.variable("SN", SN), label, "lit", false);
    const ExprId lit = b_.variable("lit", zero);
    if (!plan_.stable_attenuation) {
      body.push_back(
          accumulate("I", b_.div(lit, b_.max(r2v, b_.literal(1, position_))), {label, "attenuation"}, compensated()));
      return body;
    }
    body.push_back(comment("r^2 overflows beyond ~1.8e19 in fp32; dividing by r twice does not."));
    const ExprId r = b_.call(length_, {dv});
    body.push_back(let("r", r, {label, "attenuation"}));
    const ExprId rv = b_.variable("r", r);
    const ExprId attenuated =
        b_.select(b_.compare(Op::Greater, rv, b_.literal(1, position_)), b_.div(b_.div(lit, rv), rv), lit);
    body.push_back(accumulate("I", attenuated, {label, "attenuation"}, compensated()));
    return body;
  }

  bool compensated() const { return plan_.sum == SumForm::Compensated; }

  Statement block(std::string comment_text, std::vector<Statement> body) {
    Statement s = statement(Statement::Kind::Block);
    s.text = std::move(comment_text);
    s.body = std::move(body);
    return s;
  }

  Statement loop(std::string comment_text, const RuntimeLights& r, LightRef::Kind kind, std::string count_member,
                 std::vector<Statement> body) {
    Statement s = statement(Statement::Kind::Loop);
    s.text = std::move(comment_text);
    s.loop_bound = r.count_in_block ? std::move(count_member) : fmt::format("{}u", r.count);
    s.loop_bound_in_block = r.count_in_block;
    s.loop_over = kind;
    s.loop_count = r.count;
    s.body = std::move(body);
    return s;
  }

  ExprId light_value(Quantity q, const LightRef& light) {
    SceneValueRef ref;
    ref.quantity = q;
    ref.light = light;
    return b_.scene(ref, Width::Binary32, Shape::Vec3);
  }

  static SceneValueRef baked(Quantity quantity, const LightRef& light, const std::array<double, 3>& value) {
    SceneValueRef ref;
    ref.quantity = quantity;
    ref.light = light;
    ref.baked = true;
    ref.value = value;
    return ref;
  }
  static SceneValueRef baked(Quantity quantity, LightRef::Kind kind, const Elements& each) {
    SceneValueRef ref = baked(quantity, LightRef{kind, 0, true}, each.values.front());
    ref.array = each.array;
    ref.elements = each.values;
    return ref;
  }

  // Baked lights of one kind and the same terms as one loop: their values
  // in constant arrays named `noun`N_..., read at i. `make(position, terms,
  // light, label)` gives one light's statements.
  template <class Light, typename Make>
  Statement baked_loop(const std::vector<Light>& lights, const BakedLoop& group, std::size_t number,
                       LightRef::Kind kind, const std::string& noun, Quantity where, Make make) {
    const std::string prefix = fmt::format("{}{}_", noun, number);
    Elements at{prefix + (where == Quantity::ToLight ? "to_light" : "position"), {}}, diffuse{prefix + "diffuse", {}},
        specular{prefix + "specular", {}};
    Statement s = statement(Statement::Kind::Loop);
    for (std::size_t k : group.lights) {
      const Light& l = lights[k];
      if constexpr (std::is_same_v<Light, BakedDirectional>) at.values.push_back(l.to_light);
      else at.values.push_back(l.position);
      if (l.diffuse) diffuse.values.push_back(held_constant(l.diffuse->constant));
      if (l.specular) specular.values.push_back(held_constant(l.specular->constant));
      s.loop_lights.push_back(l.scene_index);
    }
    const Light& first = lights[group.lights.front()];
    const std::string label = fmt::format("{} loop {}", noun, number);
    s.text = fmt::format("{} {} lights, values from constant arrays", group.lights.size(), noun);
    s.loop_count = group.lights.size();
    s.loop_bound = fmt::format("{}u", s.loop_count);
    s.loop_over = kind;
    s.body = make(baked(where, kind, at),
                  LightTerms{first.diffuse, first.specular, first.diffuse ? &diffuse : nullptr,
                             first.specular ? &specular : nullptr},
                  LightRef{kind, 0, true}, label);
    return s;
  }

  // A kind's baked lights in scene order, each unrolled, or the loop of its
  // group where its first member stands.
  template <class Light, typename Unrolled, typename Looped>
  void baked_lights(std::vector<Statement>& body, const std::vector<Light>& lights, const std::vector<BakedLoop>& loops,
                    Unrolled unrolled, Looped looped) {
    for (std::size_t k = 0; k < lights.size(); ++k) {
      const auto group = std::find_if(loops.begin(), loops.end(), [&](const BakedLoop& l) {
        return std::find(l.lights.begin(), l.lights.end(), k) != l.lights.end();
      });
      if (group == loops.end()) body.push_back(unrolled(lights[k]));
      else if (group->lights.front() == k)
        body.push_back(looped(*group, static_cast<std::size_t>(group - loops.begin())));
    }
  }

  // A run-time list's lights: one loop, or one block each. `make(light, label)`
  // gives one light's statements.
  template <typename Make>
  void runtime_lights(std::vector<Statement>& body, const RuntimeLights& r, LightRef::Kind kind,
                      const std::string& noun, Make make) {
    if (r.loop) {
      body.push_back(loop(noun + " lights, values from the block", r, kind, "values." + noun + "_count",
                          make(LightRef{kind, 0, true}, noun + " lights (loop)")));
      return;
    }
    for (std::size_t i = 0; i < r.count; ++i) {
      const std::string label = fmt::format("{} light {}", noun, i);
      body.push_back(block(label, make(LightRef{kind, i, false}, label)));
    }
  }

  void lights(std::vector<Statement>& body) {
    using Kind = LightRef::Kind;
    baked_lights(
        body, plan_.directional, plan_.directional_loops,
        [&](const BakedDirectional& l) {
          const SceneValueRef ref = baked(Quantity::ToLight, {Kind::Directional, l.scene_index, false}, l.to_light);
          const std::string label = fmt::format("directional light {}", l.scene_index);
          return block(label, directional(b_.scene(ref, geometry_, Shape::Vec3), true, {l.diffuse, l.specular},
                                          ref.light, label));
        },
        [&](const BakedLoop& group, std::size_t number) {
          return baked_loop(
              plan_.directional, group, number, Kind::Directional, "directional", Quantity::ToLight,
              [&](const SceneValueRef& S, const LightTerms& t, const LightRef& light, const std::string& label) {
                return directional(b_.scene(S, geometry_, Shape::Vec3), false, t, light, label);
              });
        });
    if (const auto& r = plan_.runtime_directional)
      runtime_lights(body, *r, Kind::Directional, "directional", [&](const LightRef& light, const std::string& label) {
        const ExprId S = b_.unary(Op::Negate, b_.call(normalize_, {light_value(Quantity::LightDirection, light)}));
        return directional(S, false, {r->diffuse, r->specular}, light, label);
      });
    baked_lights(
        body, plan_.point, plan_.point_loops,
        [&](const BakedPoint& l) {
          const SceneValueRef ref = baked(Quantity::LightPosition, {Kind::Point, l.scene_index, false}, l.position);
          const std::string label = fmt::format("point light {}", l.scene_index);
          return block(label, point(b_.scene(ref, position_, Shape::Vec3), {l.diffuse, l.specular}, ref.light, label));
        },
        [&](const BakedLoop& group, std::size_t number) {
          return baked_loop(
              plan_.point, group, number, Kind::Point, "point", Quantity::LightPosition,
              [&](const SceneValueRef& position, const LightTerms& t, const LightRef& light, const std::string& label) {
                return point(b_.scene(position, position_, Shape::Vec3), t, light, label);
              });
        });
    if (const auto& r = plan_.runtime_point)
      runtime_lights(body, *r, Kind::Point, "point", [&](const LightRef& light, const std::string& label) {
        return point(light_value(Quantity::LightPosition, light), {r->diffuse, r->specular}, light, label);
      });
  }

  Function illumination_function() {
    const Parameter position{"position", position_, Shape::Vec3}, normal{"normal", position_, Shape::Vec3};
    Function f = signature("phongc_illumination", sums_, sum_shape_, {position, normal});
    f.comment = "I, the illumination, before the surface colour.";
    position_param_ = b_.parameter(position);
    const ExprId ambient = plan_.ambient ? term(*plan_.ambient, Field::Ambient, {}) : zero_sum();
    f.body.push_back(let("I", ambient, {"", "ambient"}));
    const ExprId I = b_.variable("I", ambient);
    if (compensated()) f.body.push_back(let("Ic", zero_sum(), {"", "ambient"}));
    const ExprId N = b_.call(normalize_, {b_.parameter(normal)});
    f.body.push_back(let("N", N, {"", "normal"}));
    n_ = b_.variable("N", N);
    f.body.push_back(comment("A zero normal has no orientation: it receives ambient light only."));
    f.body.push_back(return_if(b_.compare(Op::Equal, n_, zero_vector()), I, false, {"", "normal"}));
    if (plan_.needs_view()) {
      SceneValueRef camera;
      camera.quantity = Quantity::Camera;
      camera.baked = !plan_.camera_in_block;
      camera.value = plan_.camera;
      const ExprId c = b_.scene(camera, camera.baked ? position_ : Width::Binary32, Shape::Vec3);
      const ExprId V = b_.call(normalize_, {b_.sub(c, position_param_)});
      f.body.push_back(let("V", V, {"", "view"}));
      v_ = b_.variable("V", V);
    }
    lights(f.body);
    f.body.push_back(give_back(I));
    return f;
  }

  Function lighting_function() {
    const Parameter position{"position", Width::Binary32, Shape::Vec3}, normal{"normal", Width::Binary32, Shape::Vec3},
        texel{"texel", Width::Binary32, Shape::Vec3};
    std::vector<Parameter> parameters{position, normal};
    if (plan_.takes_texel()) parameters.push_back(texel);
    Function f = signature("phongc_lighting", sums_, Shape::Vec3, parameters);
    ExprId I = b_.call(program_.illumination, {b_.parameter(position), b_.parameter(normal)});
    if (plan_.scalar) I = b_.convert(I, sums_, Shape::Vec3);
    f.body.push_back(let("I", I, {"", "colour"}));
    const ExprId Iv = b_.variable("I", I);
    auto times_texel = [&] { return give_back(b_.mul(Iv, b_.parameter(texel)), {"", "colour"}); };
    auto times_color = [&] {
      SceneValueRef ref;
      ref.quantity = Quantity::Color;
      return give_back(b_.mul(Iv, b_.scene(ref, Width::Binary32, Shape::Vec3)), {"", "colour"});
    };
    auto if_flag = [&](std::uint32_t flag, Statement then) {
      Statement s = statement(Statement::Kind::IfFlag, then.owner);
      s.flag = flag;
      s.body.push_back(std::move(then));
      return s;
    };
    switch (plan_.color_source) {
      case ColorSource::Texture: f.body.push_back(times_texel()); break;
      case ColorSource::Uniform: f.body.push_back(times_color()); break;
      case ColorSource::Flagged:
        f.body.push_back(if_flag(kFlagMultiplyByTexel, times_texel()));
        f.body.push_back(if_flag(kFlagMultiplyByColor, times_color()));
        f.body.push_back(give_back(Iv));
        break;
      case ColorSource::Folded:
      case ColorSource::Unused: f.body.push_back(give_back(Iv)); break;
    }
    return f;
  }

  const Plan& plan_;
  Program program_;
  Builder b_;
  const Width geometry_;   // Directions, dot products, the specular power.
  const Width position_;   // Positions and distances.
  const Width power_;      // The specular factor: the geometry's, or binary32 in mixed fp16.
  const Width sums_;       // I and the constants it sums: fp32 even for fp16.
  const Shape sum_shape_;  // One float when every term is grey.
  int normalize_ = -1, direction_ = -1, length_ = -1, specular_ = -1;
  ExprId position_param_ = 0, n_ = 0, v_ = 0;
};

}  // namespace

Program lower(const Plan& plan) { return Lowering(plan).run(); }

}  // namespace phongc::graph
