#pragma once
// Stage between analyse and emit/bound: the one description of what a
// shader computes. lower(plan) turns the plan into typed operations (each
// with its floating-point width, and `precise` where it matters) arranged in
// statements and functions. emit prints the GLSL from it; bound walks the
// same operations with the Vulkan specification's precision of each, so a
// change to what is emitted changes the bound by construction. The reference
// evaluator never sees it: it stays an independent statement of the model.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/float_format.h"

namespace phongc::graph {

// The binary format an operation computes and rounds its result in.
enum class Width { Binary16, Binary32, Binary64 };
const FloatFormat& format_of(Width width);
// GLSL widens the narrower operand of a binary operation, exactly.
inline Width wider(Width a, Width b) { return a > b ? a : b; }

enum class Shape { Scalar, Vec3, Bool };

enum class Op {
  // Leaves.
  Parameter,   // A function's parameter, by name.
  Variable,    // A value named by an earlier statement, by name.
  Literal,     // A number the algorithm fixes (0, 1, 2, 0.5, a cut-off), splat for a Vec3.
  SceneValue,  // A value of the scene, baked into the shader or read from the block: see Quantity.
  // Arithmetic; the width is the wider operand's (Convert's is its own).
  Add,
  Sub,
  Mul,
  Div,
  Negate,
  Dot,
  Max,
  Abs,
  Component,  // .x, .y or .z of a Vec3: `index`.
  InverseSqrt,
  Sqrt,
  Exp,      // binary64: phongc_exp64 (GLSL.std.450 takes no doubles).
  Pow,      // binary64: phongc_pow64.
  Log1p,    // phongc_log1p, the library's log(1 + z).
  Convert,  // Explicitly into `width`: a constructor, vec3(v) or float(x).
  Call,     // A function of the program, `callee`.
  // Conditions (Shape::Bool).
  Equal,
  Less,
  Greater,
  GreaterEqual,
  Or,
  Select,  // args[0] ? args[1] : args[2].
};

// Which value of the scene a SceneValue stands for.
enum class Quantity {
  Camera,          // The camera position.
  LightPosition,   // A point light's position.
  LightDirection,  // A directional light's direction (the block's; the shader negates and normalises it).
  ToLight,         // A baked directional light's S = -normalize(direction), normalised in double.
  Folded,          // A term's constant folded at build time: the product of the baked factors.
  Material,        // The material's `field` constant, from the block.
  Intensity,       // The light's `field` intensity (the scene's ambient for Field::Ambient), from the block.
  Shininess,       // alpha.
  Color,           // The material's constant colour C, from the block.
};

enum class Field { Ambient, Diffuse, Specular };

// The light a value belongs to: none (material, camera, ambient), a
// directional or a point light by its index in the scene's list, or the
// loop's `i`.
struct LightRef {
  enum class Kind { None, Directional, Point } kind = Kind::None;
  std::size_t index = 0;
  bool loop = false;  // The index is the loop variable i.
};

struct SceneValueRef {
  Quantity quantity = Quantity::Camera;
  Field field = Field::Ambient;
  LightRef light;
  bool baked = false;             // Printed as a literal (or array[i], below), else read from the block.
  std::array<double, 3> value{};  // The baked literal (a scalar is value[0]).
  // Folded: which factors the literal holds (the others are read from the
  // block and multiplied in by the shader).
  bool folds_material = false;
  bool folds_light = false;
  bool folds_color = false;
  // A baked value of a loop's light (light.loop): the constant array
  // `array`, one element a light in the loop's order, which the emitter
  // declares above the function holding the loop; the value is array[i].
  std::string array;
  std::vector<std::array<double, 3>> elements;
};

using ExprId = std::uint32_t;

struct Expr {
  Op op = Op::Literal;
  Width width = Width::Binary32;
  Shape shape = Shape::Scalar;
  std::vector<ExprId> args;
  double number = 0;    // Literal.
  int index = 0;        // Component; Call: the callee's index in Program::functions.
  std::string name;     // Parameter, Variable.
  SceneValueRef scene;  // SceneValue.
};

// What a statement's operations are for: explain counts them per light and term.
struct Owner {
  std::string light;  // "" (the surface), "directional light 0", "point lights (loop)", ...
  std::string term;   // "normal", "view", "ambient", "direction", "diffuse", "specular", "attenuation", "colour"
};

struct Statement {
  enum class Kind {
    Let,         // [const] [precise] T name = value;
    Accumulate,  // name += value; (Kahan's phongc_add(name, name_c, value) when compensated)
    ReturnIf,    // if (condition) { return value; }
    Return,      // return value;
    Block,       // // comment, then { body }
    Loop,        // // comment, then for (uint i = 0u; i < loop_bound; ++i) { body }
    IfFlag,      // if ((values.flags & flag u) != 0u) body: one statement on the line, or a block.
    Comment,     // // text
  } kind = Kind::Let;
  std::string name;
  ExprId value = 0;
  ExprId condition = 0;
  bool constant = false;     // Let: `const`.
  bool precise = false;      // Let: `precise`: no reassociation, no contraction.
  bool compensated = false;  // Accumulate: Kahan's sum into name and its compensation name + "c".
  // ReturnIf: a shortcut the model does not take (the chain's cut-off below
  // which x^n is negligible): the model's value is what the statements after
  // it compute, and the returned value only approximates it. Otherwise the
  // return is one of the model's rules (a zero normal receives ambient only).
  bool shortcut = false;
  std::string text;                  // Comment, Block, Loop: the comment line(s).
  std::string loop_bound;            // Loop: the bound's GLSL ("4u", "values.point_count").
  bool loop_bound_in_block = false;  // Loop: to the scene's light count (uber-shader).
  LightRef::Kind loop_over = LightRef::Kind::None;
  std::size_t loop_count = 0;  // Loop: the lights in the block's array, or the baked lights it covers.
  // Loop over baked lights: the scene index of each iteration's light (empty:
  // the block's lights 0, 1, ...). Its constant arrays are printed above its function.
  std::vector<std::size_t> loop_lights;
  std::uint32_t flag = 0;  // IfFlag.
  std::vector<Statement> body;
  Owner owner;
};

// How a function's result depends on its arguments' errors, where walking
// its operations one by one would lose the correlation between them (the
// largest component divides every component of the same vector).
enum class Sensitivity {
  PerOperation,  // Walk the body with the arguments' enclosures.
  // args[0] a vector v, optionally args[1] its squared length: the result is
  // v / |v|, which moves by at most |dv|_1 / |v| per component when v moves
  // by dv, and by the squared length's relative error / 2 times itself; the
  // body is walked at the arguments' exact values for its own roundings.
  Direction,
  // args[0] a vector v: the result |v| moves by at most |dv|_1.
  Length,
};

struct Parameter {
  std::string name;
  Width width = Width::Binary32;
  Shape shape = Shape::Vec3;
};

struct Function {
  std::string name;
  std::string comment;  // Printed above it, line by line.
  Width width = Width::Binary32;
  Shape shape = Shape::Vec3;
  std::vector<Parameter> parameters;
  std::vector<Statement> body;
  Sensitivity sensitivity = Sensitivity::PerOperation;
};

// One shader's computation. `functions` in print order: the utilities come
// before the library's functions (emit's template), the lighting after.
struct Program {
  std::vector<Expr> exprs;
  std::vector<Function> functions;
  std::size_t utilities = 0;  // functions[0, utilities) print before the library.
  int illumination = -1;      // phongc_illumination's index.
  int lighting = -1;          // phongc_lighting's index: the shaders' entry into the graph.

  const Expr& at(ExprId id) const { return exprs[id]; }
  // Whether any reachable expression uses `op` at `width` (nullopt: any width);
  // the library functions the shader needs follow from it.
  bool uses(Op op, std::optional<Width> width = std::nullopt) const;
  bool compensated() const;  // Some statement is Kahan's sum.
  // The width of the first reachable use of `op` (the library function the
  // shader needs is written in it); nullopt where none is used.
  std::optional<Width> width_of(Op op) const;
};

// The expressions a statement evaluates itself (its nested statements' are
// theirs): a Let's, a sum's or a return's value, a return-if's condition and value.
std::vector<ExprId> roots(const Statement& s);
// Whether `id` or an expression under it satisfies `found`.
bool any_under(const Program& p, ExprId id, const std::function<bool(const Expr&)>& found);

// Operations per owner, in first-appearance order: a call counts its
// callee's operations (every path), leaves count nothing.
struct OperationCount {
  Owner owner;
  std::size_t operations = 0;
};
std::vector<OperationCount> count_operations(const Program& program);

}  // namespace phongc::graph
