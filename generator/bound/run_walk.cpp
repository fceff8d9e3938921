// Running a CompiledWalk: one pass over its instructions per sample.
#include "operations.h"
#include "walk.h"

namespace phongc::bound {
namespace {

// A pending return-if's value, `returned`, and what the rest of its list
// returned (none: it ended without returning). A rule of the model taken
// either way keeps the hull, the model's value from the way it takes. A
// shortcut (the chain's cut-off) takes the model's value from the rest,
// which computes it, and the shader's from either.
void combine(const Pending& p, const Value& returned, const Value* rest, Value& out) {
  if (!rest) {
    out = returned;
  } else if (!p.return_if->flag) {
    if (p.truth.exact) merged(returned, *rest, out);
    else merged(*rest, returned, out);
  } else if (!p.truth.can_be_false) {
    out = returned;
    for (int i = 0; i < 3; ++i) out.c[i].v = (*rest)[i].v;
  } else {
    merged(*rest, returned, out);
  }
}

// `exit` leaves its call with `value` (none: a list ended with a return-if
// of it pending), combined with each return-if of the call still pending,
// the innermost first, into the call's value.
void leave(const Instruction& exit, const Value* value, std::vector<Value>& slots, std::vector<Pending>& pending) {
  const auto pending_here = [&] { return !pending.empty() && pending.back().return_if->call == exit.call; };
  if (value && !pending_here()) {  // The common way out: nothing to combine.
    slots[exit.out] = *value;
    return;
  }
  Value combined[2];  // Each combination reads the one before: two in turn.
  const Value* so_far = value;
  for (int next = 0; pending_here(); next ^= 1) {
    const Pending p = pending.back();
    pending.pop_back();
    combine(p, slots[p.return_if->b], so_far, combined[next]);
    so_far = &combined[next];
  }
  slots[exit.out] = so_far ? *so_far : Value{};  // EndOfList leaves only with a return-if pending: never empty.
}

}  // namespace

void run_code(const std::vector<Instruction>& code, std::size_t begin, std::size_t end, std::vector<Value>& slots,
              std::vector<Pending>& pending) {
  for (std::size_t pc = begin; pc < end;) {
    const Instruction& in = code[pc];
    switch (in.code) {
      case Code::Operation: operate(in, slots[in.a], slots[in.b], slots[in.c], slots[in.out]); break;
      case Code::Copy: slots[in.out] = slots[in.a]; break;
      case Code::Centre: centred(slots[in.a], slots[in.out]); break;
      case Code::Direction:
        direction(in.width, slots[in.c], slots[in.a], in.b == kNoSlot ? nullptr : &slots[in.b], slots[in.out]);
        break;
      case Code::Length: length(slots[in.c], slots[in.a], slots[in.out]); break;
      case Code::Accumulate:
        if (in.a == in.out) {  // A sum into itself: its term as it was.
          const Value term = slots[in.a];
          accumulate(slots[in.out], term, in.flag);
        } else {
          accumulate(slots[in.out], slots[in.a], in.flag);
        }
        break;
      case Code::SkipReturnIf:
        if (!slots[in.a].truth.can_be_true) {
          pc = in.target;
          continue;
        }
        break;
      case Code::ReturnIf: {
        const Truth t = slots[in.a].truth;
        if (!t.can_be_false && !in.flag) {
          leave(in, &slots[in.b], slots, pending);
          pc = in.target;
          continue;
        }
        pending.push_back({&in, t});
        break;
      }
      case Code::Return:
        leave(in, &slots[in.a], slots, pending);
        pc = in.target;
        continue;
      case Code::EndOfList:
        if (!pending.empty() && pending.back().return_if->list == in.list) {
          leave(in, nullptr, slots, pending);
          pc = in.target;
          continue;
        }
        break;
      case Code::NoReturn: slots[in.out] = value_of(in.shape, in.width, anything(0)); break;
    }
    ++pc;
  }
}

WalkState::WalkState(const CompiledWalk& walk) : walk_(walk), slots_(walk.slots) { pending_.reserve(walk.return_ifs); }

std::array<double, 3> WalkState::bounds_at(const Sample& sample) {
  for (const Input& input : walk_.inputs) {
    const auto& x = input.field == Input::Field::Position ? sample.position
                    : input.field == Input::Field::Normal ? sample.normal
                                                          : sample.color;
    Value& v = slots_[input.slot];
    v = value_of(graph::Shape::Vec3, input.width);
    for (int i = 0; i < 3; ++i) v.c[i] = exact(x[i]);
  }
  pending_.clear();
  run_code(walk_.code, 0, walk_.code.size(), slots_, pending_);
  const Value& out = slots_[walk_.output];
  return {bound_of(out[0]), bound_of(out[1]), bound_of(out[2])};
}

}  // namespace phongc::bound
