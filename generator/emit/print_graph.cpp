#include "emit/print_graph.h"

#include <fmt/format.h>

#include <algorithm>

#include "emit/glsl_literal.h"

namespace phongc {
namespace {

using graph::Expr;
using graph::ExprId;
using graph::Op;
using graph::Quantity;
using graph::Shape;
using graph::Statement;
using graph::Width;

std::string type_name(Width w, Shape shape) {
  return std::string(shape == Shape::Vec3 ? vector_type(literal_type(w)) : scalar_type(literal_type(w)));
}

std::string field_name(graph::Field f) {
  return f == graph::Field::Ambient ? "ambient" : f == graph::Field::Diffuse ? "diffuse" : "specular";
}

// The block member of a light: values.directional[i], values.point[2].
std::string light_member(const graph::LightRef& l) {
  const char* list = l.kind == graph::LightRef::Kind::Directional ? "directional" : "point";
  return l.loop ? fmt::format("values.{}[i]", list) : fmt::format("values.{}[{}]", list, l.index);
}

// A baked scalar or vector, as a literal of the expression's width.
std::string baked_literal(const std::array<double, 3>& value, const Expr& e) {
  const LiteralType type = literal_type(e.width);
  return e.shape == Shape::Vec3 ? glsl_vector(value, type) : glsl_literal(value[0], type);
}

std::string scene_value(const Expr& e) {
  const graph::SceneValueRef& v = e.scene;
  if (v.baked && !v.array.empty()) return v.array + "[i]";
  if (v.baked) return baked_literal(v.value, e);
  switch (v.quantity) {
    case Quantity::Camera: return "values.camera.xyz";
    case Quantity::LightPosition: return light_member(v.light) + ".position.xyz";
    case Quantity::LightDirection: return light_member(v.light) + ".direction.xyz";
    case Quantity::Material: return "values.material_" + field_name(v.field) + ".rgb";
    case Quantity::Intensity:
      return v.light.kind == graph::LightRef::Kind::None ? "values.ambient.rgb"
                                                         : light_member(v.light) + "." + field_name(v.field) + ".rgb";
    case Quantity::Shininess: return "values.shininess";
    case Quantity::Color: return "values.material_color.rgb";
    case Quantity::ToLight:
    case Quantity::Folded: break;  // Always baked.
  }
  return {};
}

// C's precedence, higher binds tighter.
int precedence(Op op) {
  switch (op) {
    case Op::Select: return 1;
    case Op::Or: return 2;
    case Op::Equal: return 3;
    case Op::Less:
    case Op::Greater:
    case Op::GreaterEqual: return 4;
    case Op::Add:
    case Op::Sub: return 5;
    case Op::Mul:
    case Op::Div: return 6;
    case Op::Negate: return 7;
    default: return 8;
  }
}

const char* infix(Op op) {
  switch (op) {
    case Op::Add: return "+";
    case Op::Sub: return "-";
    case Op::Mul: return "*";
    case Op::Div: return "/";
    case Op::Equal: return "==";
    case Op::Less: return "<";
    case Op::Greater: return ">";
    case Op::GreaterEqual: return ">=";
    case Op::Or: return "||";
    default: return nullptr;
  }
}

// GLSL's name for a builtin, or the library function standing for one
// where GLSL.std.450 takes no doubles.
std::string function_name(const Expr& e) {
  const bool fp64 = e.width == Width::Binary64;
  switch (e.op) {
    case Op::Dot: return "dot";
    case Op::Max: return "max";
    case Op::Abs: return "abs";
    case Op::InverseSqrt: return "inversesqrt";
    case Op::Sqrt: return "sqrt";
    case Op::Exp: return fp64 ? "phongc_exp64" : "exp";
    case Op::Pow: return fp64 ? "phongc_pow64" : "pow";
    case Op::Log1p: return "phongc_log1p";
    default: return {};
  }
}

class Printer {
 public:
  explicit Printer(const graph::Program& p) : p_(p) {}

  std::string expression(ExprId id) const {
    const Expr& e = p_.at(id);
    switch (e.op) {
      case Op::Parameter:
      case Op::Variable: return e.name;
      case Op::Literal:
        return e.shape == Shape::Vec3 ? glsl_vector({e.number, e.number, e.number}, literal_type(e.width))
                                      : glsl_literal(e.number, literal_type(e.width));
      case Op::SceneValue: return scene_value(e);
      case Op::Negate: {
        // -(-x) or -(-1.0), never --x, which GLSL reads as a decrement.
        const std::string inner = operand(e.args[0], precedence(Op::Negate), false);
        return inner.front() == '-' ? fmt::format("-({})", inner) : fmt::format("-{}", inner);
      }
      case Op::Component: return operand(e.args[0], 8, false) + "." + "xyz"[e.index];
      case Op::Convert: return type_name(e.width, e.shape) + "(" + expression(e.args[0]) + ")";
      case Op::Call: return p_.functions[static_cast<std::size_t>(e.index)].name + "(" + arguments(e) + ")";
      case Op::Select:
        return fmt::format("{} ? {} : {}", operand(e.args[0], 2, false), operand(e.args[1], 2, false),
                           operand(e.args[2], 1, false));
      default: break;
    }
    if (const char* symbol = infix(e.op)) {
      const int mine = precedence(e.op);
      // (a / b) / c reads as meant; the parentheses change nothing GLSL parses.
      const bool left_div = e.op == Op::Div && p_.at(e.args[0]).op == Op::Div;
      const std::string left = left_div ? fmt::format("({})", expression(e.args[0])) : operand(e.args[0], mine, false);
      return fmt::format("{} {} {}", left, symbol, operand(e.args[1], mine, true));
    }
    return function_name(e) + "(" + arguments(e) + ")";
  }

  void statements(const std::vector<Statement>& body, int depth, std::string& out) const {
    for (const Statement& s : body) statement(s, depth, out);
  }

  // The constant arrays of a function's baked loops, each once, as its
  // body first reads them, at global scope above the function, apart from
  // its statements. (glslang still copies each into a Function variable to
  // index it: on lavapipe no placement of the arrays measured faster.)
  //   const vec3 point0_position[12] = vec3[](
  //       vec3(...),
  //       ...);
  void constant_arrays(const std::vector<Statement>& body, std::string& out) const {
    std::vector<ExprId> arrays;
    collect_arrays(body, arrays);
    for (ExprId id : arrays) {
      const Expr& e = p_.at(id);
      const std::string type = type_name(e.width, e.shape);
      out += fmt::format("const {} {}[{}] = {}[](\n", type, e.scene.array, e.scene.elements.size(), type);
      for (std::size_t k = 0; k < e.scene.elements.size(); ++k)
        out += fmt::format("    {}{}\n", baked_literal(e.scene.elements[k], e),
                           k + 1 < e.scene.elements.size() ? "," : ");");
    }
    if (!arrays.empty()) out += "\n";
  }

 private:
  std::string arguments(const Expr& e) const {
    std::vector<std::string> args;
    for (ExprId a : e.args) args.push_back(expression(a));
    return fmt::format("{}", fmt::join(args, ", "));
  }
  // An operand in parentheses where its operator binds less tightly than the
  // one it is under (or as tightly, on the right: a - (b - c)).
  std::string operand(ExprId id, int under, bool right) const {
    const std::string text = expression(id);
    const int p = precedence(p_.at(id).op);
    return p < under || (right && p == under) ? fmt::format("({})", text) : text;
  }

  static std::string indent(int depth) { return std::string(static_cast<std::size_t>(4 * depth), ' '); }

  std::string simple(const Statement& s) const {
    switch (s.kind) {
      case Statement::Kind::Let: {
        const Expr& e = p_.at(s.value);
        return fmt::format("{}{}{} {} = {};", s.constant ? "const " : "", s.precise ? "precise " : "",
                           type_name(e.width, e.shape), s.name, expression(s.value));
      }
      case Statement::Kind::Accumulate:
        return s.compensated ? fmt::format("phongc_add({}, {}c, {});", s.name, s.name, expression(s.value))
                             : fmt::format("{} += {};", s.name, expression(s.value));
      case Statement::Kind::Return: return fmt::format("return {};", expression(s.value));
      default: return {};
    }
  }

  void statement(const Statement& s, int depth, std::string& out) const {
    const std::string pad = indent(depth);
    switch (s.kind) {
      case Statement::Kind::Let:
      case Statement::Kind::Accumulate:
      case Statement::Kind::Return: out += pad + simple(s) + "\n"; return;
      case Statement::Kind::Comment: out += pad + "// " + s.text + "\n"; return;
      case Statement::Kind::ReturnIf:
        out += fmt::format("{}if ({}) {{\n{}    return {};\n{}}}\n", pad, expression(s.condition), pad,
                           expression(s.value), pad);
        return;
      case Statement::Kind::IfFlag: {
        const std::string test = fmt::format("if ((values.flags & {}u) != 0u)", s.flag);
        // A guarded sum reads as one line; a guarded return as a block.
        if (s.body.size() == 1 && s.body[0].kind == Statement::Kind::Accumulate) {
          out += pad + test + " " + simple(s.body[0]) + "\n";
          return;
        }
        out += pad + test + " {\n";
        statements(s.body, depth + 1, out);
        out += pad + "}\n";
        return;
      }
      case Statement::Kind::Block:
        out += pad + "// " + s.text + "\n" + pad + "{\n";
        statements(s.body, depth + 1, out);
        out += pad + "}\n";
        return;
      case Statement::Kind::Loop:
        out += fmt::format("{}// {}\n{}for (uint i = 0u; i < {}; ++i) {{\n", pad, s.text, pad, s.loop_bound);
        statements(s.body, depth + 1, out);
        out += pad + "}\n";
        return;
    }
  }

  void collect_arrays(const std::vector<Statement>& body, std::vector<ExprId>& out) const {
    for (const Statement& s : body) {
      for (ExprId root : graph::roots(s)) collect_arrays(root, out);
      collect_arrays(s.body, out);
    }
  }
  void collect_arrays(ExprId id, std::vector<ExprId>& out) const {
    const Expr& e = p_.at(id);
    if (e.op == Op::SceneValue && !e.scene.array.empty() &&
        std::none_of(out.begin(), out.end(), [&](ExprId seen) { return p_.at(seen).scene.array == e.scene.array; }))
      out.push_back(id);
    for (ExprId a : e.args) collect_arrays(a, out);
  }

  const graph::Program& p_;
};

std::string print_function(const graph::Program& program, const graph::Function& f) {
  std::string out;
  Printer(program).constant_arrays(f.body, out);
  std::size_t start = 0;
  while (!f.comment.empty() && start <= f.comment.size()) {
    std::size_t end = f.comment.find('\n', start);
    if (end == std::string::npos) end = f.comment.size();
    out += "// " + f.comment.substr(start, end - start) + "\n";
    start = end + 1;
  }
  std::vector<std::string> parameters;
  for (const auto& p : f.parameters) parameters.push_back(type_name(p.width, p.shape) + " " + p.name);
  out += fmt::format("{} {}({}) {{\n", type_name(f.width, f.shape), f.name, fmt::join(parameters, ", "));
  Printer(program).statements(f.body, 1, out);
  return out + "}\n";
}

}  // namespace

LiteralType literal_type(Width w) {
  return w == Width::Binary16 ? LiteralType::Half : w == Width::Binary64 ? LiteralType::Double : LiteralType::Float;
}

std::string print_functions(const graph::Program& program, std::size_t first, std::size_t last) {
  std::string out;
  for (std::size_t i = first; i < last; ++i) {
    out += '\n';
    out += print_function(program, program.functions[i]);
  }
  return out;
}

}  // namespace phongc
