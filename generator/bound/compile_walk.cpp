// Program + scene -> CompiledWalk. The compiler follows the statements in
// the order the walk runs them (docs/architecture.md),
// with names resolved to slots as it goes:
//
// - A call is inlined: its parameters bound to the argument slots, its
//   return-ifs and returns jumping to its end. A Direction or Length
//   function's body is compiled on centred copies of its arguments, then
//   widened by the sensitivity (operations.h).
// - A loop is unrolled over its lights (the block's, or a baked loop's),
//   and a flag test decided by the scene's flags, so every value of a
//   light is a constant of its own.
// - Literals and scene values are constant slots, and so is every operation
//   (and call) whose operands all are: computed here, once, by the same
//   code the samples run.
// - A slot is written by one instruction per sample, except where a sum
//   changes it in place: a binding a sum changes gets a slot of its own (a
//   Copy), and so does a value a return-if keeps pending while such a sum
//   may still change it.
#include <algorithm>
#include <string>

#include "analyse/plan.h"
#include "leaves.h"
#include "operations.h"
#include "walk.h"

namespace phongc::bound {
namespace {

using graph::Op;
using graph::Shape;
using graph::Statement;
using graph::Width;

// The names a function's statements sum into, nested ones included.
void summed_names(const std::vector<Statement>& body, std::vector<std::string>& out) {
  for (const Statement& s : body) {
    if (s.kind == Statement::Kind::Accumulate) out.push_back(s.name);
    summed_names(s.body, out);
  }
}

class Compiler {
 public:
  Compiler(const graph::Program& program, const Scene& scene) : p_(program), scene_(scene) {
    none_ = constant(value_of(Shape::Scalar, Width::Binary32, anything(0)));
    summed_.resize(p_.functions.size());
    for (std::size_t i = 0; i < p_.functions.size(); ++i) summed_names(p_.functions[i].body, summed_[i]);
  }

  CompiledWalk run() && {
    const graph::Function& lighting = function(p_.lighting);
    std::vector<Slot> args;
    for (const graph::Parameter& parameter : lighting.parameters) {
      const Input::Field field = parameter.name == "position" ? Input::Field::Position
                                 : parameter.name == "normal" ? Input::Field::Normal
                                                              : Input::Field::Texel;
      args.push_back(slot(Kind::Own));
      walk_.inputs.push_back({args.back(), field, parameter.width});
    }
    walk_.output = call(p_.lighting, args);
    const auto is_return_if = [](const Instruction& in) { return in.code == Code::ReturnIf; };
    walk_.return_ifs = static_cast<std::size_t>(std::count_if(walk_.code.begin(), walk_.code.end(), is_return_if));
    return std::move(walk_);
  }

 private:
  // What a slot holds: a value no sample changes; a value just computed, its
  // one reader's own; or a binding's, which other readers may share.
  enum class Kind { Constant, Own, Bound };
  struct SlotInfo {
    Kind kind = Kind::Own;
    bool summed = false;  // A sum changes it in place.
  };
  struct Binding {
    const std::string* name;
    Slot slot;
  };
  using Env = std::vector<Binding>;
  // One inlined call.
  struct Call {
    std::uint32_t id;
    Slot result;
    std::size_t function;
    std::vector<std::size_t> exits;  // Instructions that jump to its end.
  };

  const graph::Function& function(int index) const { return p_.functions.at(static_cast<std::size_t>(index)); }

  Slot slot(Kind kind) {
    walk_.slots.emplace_back();
    info_.push_back({kind, false});
    return static_cast<Slot>(walk_.slots.size() - 1);
  }
  Slot constant(const Value& v) {
    const Slot s = slot(Kind::Constant);
    walk_.slots[s] = v;
    return s;
  }
  bool is_constant(Slot s) const { return s == kNoSlot || info_[s].kind == Kind::Constant; }
  std::size_t emit(const Instruction& in) {
    walk_.code.push_back(in);
    return walk_.code.size() - 1;
  }
  Slot copy(Slot from) {
    Instruction in;
    in.code = Code::Copy;
    in.a = from;
    in.out = slot(Kind::Own);
    emit(in);
    return in.out;
  }

  Slot lookup(const Env& env, const std::string& name) const {
    for (auto it = env.rbegin(); it != env.rend(); ++it)
      if (*it->name == name) return it->slot;
    return kNoSlot;
  }

  // The slot `name` is bound to in `call`: `value`'s own, unless a sum
  // could change a value another reader shares.
  Slot bind(Slot value, const std::string& name, const Call& call) {
    const auto& summed = summed_[call.function];
    const bool changes = std::find(summed.begin(), summed.end(), name) != summed.end();
    const SlotInfo was = info_[value];
    if (was.kind == Kind::Own) {
      info_[value] = {Kind::Bound, changes};
      return value;
    }
    if (!changes && !was.summed) return value;  // A constant, or a binding no sum changes: shared.
    const Slot own = copy(value);
    info_[own] = {Kind::Bound, changes};
    return own;
  }

  Slot expression(graph::ExprId id, const Env& env) {
    const graph::Expr& e = p_.exprs.at(id);
    switch (e.op) {
      case Op::Parameter:
      case Op::Variable: {
        const Slot s = lookup(env, e.name);
        return s == kNoSlot ? none_ : s;
      }
      case Op::Literal: return constant(literal_value(e));
      case Op::SceneValue: return constant(scene_value(e, scene_, loop_));
      case Op::Call: {
        std::vector<Slot> args;
        for (graph::ExprId a : e.args) args.push_back(expression(a, env));
        return call(e.index, args);
      }
      default: break;
    }
    Instruction in;
    in.op = e.op;
    in.width = e.width;
    in.shape = e.shape;
    in.index = e.index;
    in.format = &graph::format_of(e.width);
    in.allowance = allowance_of(e.op, e.width);
    // x * x and dot(v, v) of one value: squares, never negative.
    in.flag = (e.op == Op::Mul || e.op == Op::Dot) && e.args.size() >= 2 && e.args[0] == e.args[1];
    Slot* operands[] = {&in.a, &in.b, &in.c};
    for (std::size_t i = 0; i < 3; ++i) {
      if (i >= e.args.size()) *operands[i] = none_;
      else if (i > 0 && e.args[i] == e.args[i - 1]) *operands[i] = *operands[i - 1];  // One value, read twice.
      else *operands[i] = expression(e.args[i], env);
    }
    if (is_constant(in.a) && is_constant(in.b) && is_constant(in.c)) {
      Value v;
      operate(in, walk_.slots[in.a], walk_.slots[in.b], walk_.slots[in.c], v);
      return constant(v);
    }
    in.out = slot(Kind::Own);
    emit(in);
    return in.out;
  }

  // A call of function `index`, walked as its sensitivity says; on constant
  // arguments, run here once and its value made a constant.
  Slot call(int index, const std::vector<Slot>& args) {
    const graph::Function& f = function(index);
    // GLSL has no recursion, nor has a lowered graph; an edited one that
    // recursed would be inlined forever. Deeper than any shader: no promise.
    if (depth_ == kDeepestCall) return none_;
    ++depth_;
    const std::size_t begin = walk_.code.size();
    Slot out = kNoSlot;
    if (f.sensitivity == graph::Sensitivity::PerOperation) {
      out = body(static_cast<std::size_t>(index), args);
    } else {
      std::vector<Slot> centres;
      for (Slot a : args) {
        if (is_constant(a)) {
          Value centre;
          centred(walk_.slots[a], centre);
          centres.push_back(constant(centre));
          continue;
        }
        Instruction in;
        in.code = Code::Centre;
        in.a = a;
        in.out = slot(Kind::Own);
        emit(in);
        centres.push_back(in.out);
      }
      Instruction in;
      in.code = f.sensitivity == graph::Sensitivity::Direction ? Code::Direction : Code::Length;
      in.width = f.width;
      in.format = &graph::format_of(f.width);
      in.a = args.empty() ? none_ : args[0];
      in.b = args.size() > 1 ? args[1] : kNoSlot;
      in.c = body(static_cast<std::size_t>(index), centres);
      in.out = slot(Kind::Own);
      emit(in);
      out = in.out;
    }
    if (std::all_of(args.begin(), args.end(), [&](Slot a) { return is_constant(a); })) {
      std::vector<Pending> pending;
      run_code(walk_.code, begin, walk_.code.size(), walk_.slots, pending);
      walk_.code.resize(begin);
      info_[out].kind = Kind::Constant;
    }
    --depth_;
    return out;
  }

  // Function `index`'s statements on `args`, inlined: the slot its value is in.
  Slot body(std::size_t index, const std::vector<Slot>& args) {
    const graph::Function& f = p_.functions[index];
    Call call{next_call_++, slot(Kind::Own), index, {}};
    Env env;
    for (std::size_t i = 0; i < f.parameters.size(); ++i)
      env.push_back({&f.parameters[i].name, bind(i < args.size() ? args[i] : none_, f.parameters[i].name, call)});
    if (!statements(f.body, env, call)) {
      Instruction in;
      in.code = Code::NoReturn;
      in.shape = f.shape;
      in.width = f.width;
      in.out = call.result;
      emit(in);
    }
    for (std::size_t exit : call.exits) walk_.code[exit].target = static_cast<std::uint32_t>(walk_.code.size());
    return call.result;
  }

  // An instruction that leaves `call` (returns from it) where it runs.
  void emit_exit(Instruction in, Call& call) {
    in.call = call.id;
    in.out = call.result;
    call.exits.push_back(emit(in));
  }

  // One statement list (a graph::Statement body); whether it surely returned.
  bool statements(const std::vector<Statement>& list, Env& env, Call& call) {
    const std::uint32_t id = next_list_++;
    bool may_pend = false;  // A return-if of this list may be pending at its end.
    for (const Statement& s : list) {
      switch (s.kind) {
        case Statement::Kind::Let: {
          const Slot value = expression(s.value, env);
          env.push_back({&s.name, bind(value, s.name, call)});
          break;
        }
        case Statement::Kind::Accumulate: {
          const Slot term = expression(s.value, env);
          const Slot sum = lookup(env, s.name);
          if (sum == kNoSlot) break;  // Nothing of that name to sum into.
          Instruction in;
          in.code = Code::Accumulate;
          in.flag = s.compensated;
          in.a = term;
          in.out = sum;
          emit(in);
          break;
        }
        case Statement::Kind::Return: {
          Instruction in;
          in.code = Code::Return;
          in.a = expression(s.value, env);
          emit_exit(in, call);
          return true;
        }
        case Statement::Kind::ReturnIf: {
          const Slot condition = expression(s.condition, env);
          const Truth t = walk_.slots[condition].truth;
          if (is_constant(condition) && !t.can_be_true) break;  // Never returns.
          std::size_t skip = 0;
          if (!is_constant(condition)) {
            Instruction in;
            in.code = Code::SkipReturnIf;
            in.a = condition;
            skip = emit(in);
          }
          Instruction in;
          in.code = Code::ReturnIf;
          in.a = condition;
          in.b = expression(s.value, env);
          if (info_[in.b].summed) in.b = copy(in.b);  // Kept as it is now, while the rest may sum into it.
          in.flag = s.shortcut;
          in.list = id;
          emit_exit(in, call);
          if (!is_constant(condition)) walk_.code[skip].target = static_cast<std::uint32_t>(walk_.code.size());
          else if (!t.can_be_false && !s.shortcut) return true;  // Surely returns.
          may_pend = true;
          break;
        }
        case Statement::Kind::Block: {
          const std::size_t depth = env.size();
          if (statements(s.body, env, call)) return true;
          env.resize(depth);  // Its own names go; the sums it changed stay.
          break;
        }
        case Statement::Kind::Loop: {
          const std::size_t lights = s.loop_over == graph::LightRef::Kind::Point ? scene_.point_lights.size()
                                                                                 : scene_.directional_lights.size();
          const std::size_t n = !s.loop_lights.empty()  ? s.loop_lights.size()
                                : s.loop_bound_in_block ? lights
                                                        : std::min(s.loop_count, lights);
          for (std::size_t k = 0; k < n; ++k) {
            loop_ = {s.loop_lights.empty() ? k : s.loop_lights[k], k};
            const std::size_t depth = env.size();
            if (statements(s.body, env, call)) return true;
            env.resize(depth);
          }
          break;
        }
        case Statement::Kind::IfFlag:
          if ((uber_flags(scene_.material) & s.flag) != 0 && statements(s.body, env, call)) return true;
          break;
        case Statement::Kind::Comment: break;
      }
    }
    if (may_pend) {
      Instruction in;
      in.code = Code::EndOfList;
      in.list = id;
      emit_exit(in, call);
    }
    return false;
  }

  const graph::Program& p_;
  const Scene& scene_;
  CompiledWalk walk_;
  std::vector<SlotInfo> info_;
  std::vector<std::vector<std::string>> summed_;  // Per function: summed_names.
  Slot none_ = kNoSlot;                           // What a name bound to nothing reads: anything.
  std::uint32_t next_call_ = 0, next_list_ = 0;
  LoopLight loop_;  // The light an unrolled loop's body is compiled for.
  static constexpr int kDeepestCall = 64;
  int depth_ = 0;  // Calls being inlined.
};

}  // namespace

CompiledWalk compile_walk(const graph::Program& program, const Scene& scene) { return Compiler(program, scene).run(); }

}  // namespace phongc::bound
