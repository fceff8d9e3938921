#pragma once
// What each step of the walk does to the values it reads: an operation of
// the graph widened by its precision (precision.h), a sum, the hull of two
// ways a return may go, and a function's declared sensitivity
// (graph::Sensitivity) in place of walking its arguments' errors through it.
#include "interval.h"
#include "walk.h"

namespace phongc::bound {

// out = in.op(a, b, c) in in.width, of shape in.shape; an operand the
// operation does not take is ignored. A scalar is its component 0 (the
// other two are not written), a condition its truth.
void operate(const Instruction& in, const Value& a, const Value& b, const Value& c, Value& out);

// The relative allowance Instruction::allowance holds for `op` in `width`:
// division's, inversesqrt's or sqrt's, fixed by the width alone.
double allowance_of(graph::Op op, graph::Width width);

// sum += term, rounded into the sum's width, or Kahan's sum.
void accumulate(Value& sum, const Value& term, bool compensated);

// Each writes `out`, which aliases none of its operands.

// `taken` (its model value, its shape) with every component the hull of both.
void merged(const Value& taken, const Value& other, Value& out);

// `v` at its exact values: no error to carry.
void centred(const Value& v, Value& out);

// v / |v| (`width` the function's): `body` is its value walked at the
// centres, `v` the argument with its error and `squared_length`, where the
// function takes one, dot(v, v) with its own.
void direction(graph::Width width, const Value& body, const Value& v, const Value* squared_length, Value& out);

// |v|: `body` its value walked at the centre.
void length(const Value& body, const Value& v, Value& out);

}  // namespace phongc::bound
