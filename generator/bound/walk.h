#pragma once
// The bound's walk compiled: a program and a scene lowered once into a flat
// list of instructions over numbered slots (no name is looked up, no
// expression tree is recursed into per sample), then run once per sample.
// Everything that does not depend on the sample (literals, the scene's
// values, a baked direction, a run-time light's normalised direction) is
// computed once, while compiling, into the slots the instructions read.
//
// The walk it compiles is the one docs/architecture.md describes ("The bound walks the
// same graph"): compile_walk.cpp says how each statement becomes
// instructions, operations.h what each operation does to an interval.
#include <array>
#include <cstdint>
#include <vector>

#include "graph/graph.h"
#include "interval.h"
#include "scene/scene.h"

namespace phongc::bound {

using Slot = std::uint32_t;
inline constexpr Slot kNoSlot = UINT32_MAX;

enum class Code : std::uint8_t {
  Operation,  // out = op(a, b, c): an operation of the graph (operations.h).
  Copy,       // out = a: a value a sum will change, or one a pending return keeps.
  Centre,     // out = a at its exact values: what a sensitivity's body is walked at.
  // out = c, the body's value at the centres, widened by the error of a
  // (and of b, a squared length, unless kNoSlot).
  Direction,
  Length,      // out = c, likewise for graph::Sensitivity::Length.
  Accumulate,  // out += a, rounded; Kahan's sum when `flag`.
  // A return-if: SkipReturnIf jumps past it where its condition `a` cannot be
  // true; ReturnIf returns `b` where it surely is (a rule, not a shortcut),
  // and otherwise keeps `b` pending: the rest of its statement list runs and
  // whatever it returns is merged with `b` (combine() in run_walk.cpp).
  SkipReturnIf,
  ReturnIf,
  Return,     // The call returns `a`.
  EndOfList,  // A statement list ends: its call returns where a return-if of this list is pending.
  NoReturn,   // The call's body ended without returning: anything.
};

struct Instruction {
  Code code = Code::Operation;
  graph::Op op = graph::Op::Literal;  // Operation.
  graph::Width width = graph::Width::Binary32;
  graph::Shape shape = graph::Shape::Scalar;
  bool flag = false;  // Operation: Mul or Dot of a value by itself; Accumulate: compensated; ReturnIf: a shortcut.
  int index = 0;      // Operation: Component's.
  const FloatFormat* format = &kBinary32;  // graph::format_of(width), looked up once.
  double allowance = 0;                    // Operation: allowance_of(op, width) (operations.h).
  Slot out = kNoSlot, a = kNoSlot, b = kNoSlot, c = kNoSlot;
  std::uint32_t target = 0;  // SkipReturnIf: past the ReturnIf; ReturnIf, Return, EndOfList: the call's end.
  std::uint32_t list = 0;    // ReturnIf, EndOfList: the statement list (graph::Statement body) it is in.
  std::uint32_t call = 0;    // ReturnIf, Return, EndOfList: the (inlined) call it returns from.
};

// Which of the sample's values a parameter of phongc_lighting receives.
struct Input {
  Slot slot = kNoSlot;
  enum class Field { Position, Normal, Texel } field = Field::Position;
  graph::Width width = graph::Width::Binary32;
};

struct CompiledWalk {
  std::vector<Instruction> code;
  std::vector<Value> slots;  // Every slot; those no instruction writes hold their values already.
  std::vector<Input> inputs;
  Slot output = kNoSlot;       // phongc_lighting's value.
  std::size_t return_ifs = 0;  // ReturnIf instructions: at most this many are pending at once.
};

// The program's phongc_lighting for the values `scene` holds. Throws where
// the walk itself would (a light index the scene does not have).
CompiledWalk compile_walk(const graph::Program& program, const Scene& scene);

// A return-if whose condition may go either way, while the rest of its list runs.
struct Pending {
  const Instruction* return_if = nullptr;
  Truth truth;
};

// Runs code[begin, end) on `slots`: every instruction once at most, since
// every jump is forward. compile_walk runs a call on constant arguments so,
// once; WalkState runs the whole walk per sample.
void run_code(const std::vector<Instruction>& code, std::size_t begin, std::size_t end, std::vector<Value>& slots,
              std::vector<Pending>& pending);

// What a run needs beside the walk: its slots and pending returns, kept
// between samples so that no sample allocates.
class WalkState {
 public:
  explicit WalkState(const CompiledWalk& walk);
  // The bound of each channel at `sample`.
  std::array<double, 3> bounds_at(const Sample& sample);

 private:
  const CompiledWalk& walk_;
  std::vector<Value> slots_;
  std::vector<Pending> pending_;
};

}  // namespace phongc::bound
