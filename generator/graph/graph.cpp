#include "graph/graph.h"

#include <algorithm>
#include <functional>

namespace phongc::graph {

const FloatFormat& format_of(Width width) {
  switch (width) {
    case Width::Binary16: return kBinary16;
    case Width::Binary32: return kBinary32;
    case Width::Binary64: return kBinary64;
  }
  return kBinary32;
}

namespace {

// Calls `visit` on every statement of `body`, nested ones included.
void each_statement(const std::vector<Statement>& body, const std::function<void(const Statement&)>& visit) {
  for (const Statement& s : body) {
    visit(s);
    each_statement(s.body, visit);
  }
}

bool is_leaf(Op op) { return op == Op::Parameter || op == Op::Variable || op == Op::Literal || op == Op::SceneValue; }

class Counter {
 public:
  explicit Counter(const Program& p) : p_(p) {}

  std::size_t of_expression(ExprId id) {
    const Expr& e = p_.at(id);
    if (is_leaf(e.op)) return 0;
    std::size_t n = e.op == Op::Call ? of_function(static_cast<std::size_t>(e.index)) : 1;
    for (ExprId a : e.args) n += of_expression(a);
    return n;
  }
  std::size_t of_statement(const Statement& s) {
    std::size_t n = 0;
    for (ExprId r : roots(s)) n += of_expression(r);
    // Kahan's sum is four operations; a plain one, one.
    if (s.kind == Statement::Kind::Accumulate) n += s.compensated ? 4 : 1;
    return n;
  }
  std::size_t of_function(std::size_t index) {
    std::size_t n = 0;
    each_statement(p_.functions[index].body, [&](const Statement& s) { n += of_statement(s); });
    return n;
  }

 private:
  const Program& p_;
};

}  // namespace

std::vector<ExprId> roots(const Statement& s) {
  switch (s.kind) {
    case Statement::Kind::Let:
    case Statement::Kind::Accumulate:
    case Statement::Kind::Return: return {s.value};
    case Statement::Kind::ReturnIf: return {s.condition, s.value};
    default: return {};
  }
}

bool any_under(const Program& p, ExprId id, const std::function<bool(const Expr&)>& found) {
  const Expr& e = p.at(id);
  if (found(e)) return true;
  return std::any_of(e.args.begin(), e.args.end(), [&](ExprId a) { return any_under(p, a, found); });
}

std::optional<Width> Program::width_of(Op op) const {
  std::optional<Width> width;
  auto first = [&](const Expr& e) {
    if (e.op == op) width = e.width;
    return e.op == op;
  };
  for (const Function& f : functions)
    each_statement(f.body, [&](const Statement& s) {
      for (ExprId r : roots(s))
        if (!width) any_under(*this, r, first);
    });
  return width;
}

bool Program::uses(Op op, std::optional<Width> width) const {
  auto match = [&](const Expr& e) { return e.op == op && (!width || e.width == *width); };
  bool found = false;
  for (const Function& f : functions)
    each_statement(f.body, [&](const Statement& s) {
      for (ExprId r : roots(s)) found = found || any_under(*this, r, match);
    });
  return found;
}

bool Program::compensated() const {
  bool found = false;
  for (const Function& f : functions)
    each_statement(f.body, [&](const Statement& s) { found = found || s.compensated; });
  return found;
}

std::vector<OperationCount> count_operations(const Program& program) {
  std::vector<OperationCount> out;
  if (program.illumination < 0) return out;
  Counter counter(program);
  auto tally = [&](const Statement& s) {
    const std::size_t n = counter.of_statement(s);
    if (s.kind == Statement::Kind::IfFlag || s.kind == Statement::Kind::Block || s.kind == Statement::Kind::Loop ||
        s.kind == Statement::Kind::Comment || s.owner.term.empty())
      return;  // Their statements are counted themselves; a bare return computes nothing.
    auto same = [&](const OperationCount& c) { return c.owner.light == s.owner.light && c.owner.term == s.owner.term; };
    auto it = std::find_if(out.begin(), out.end(), same);
    if (it == out.end()) out.push_back({s.owner, n});
    else it->operations += n;
  };
  for (int index : {program.illumination, program.lighting}) {
    if (index < 0) continue;
    each_statement(program.functions[static_cast<std::size_t>(index)].body, [&](const Statement& s) {
      // The illumination's own call in phongc_lighting is counted by owner above.
      if (index == program.lighting && s.kind == Statement::Kind::Let) {
        const Expr& e = program.at(s.value);
        const bool calls_illumination = (e.op == Op::Call && e.index == program.illumination) ||
                                        (e.op == Op::Convert && program.at(e.args[0]).op == Op::Call &&
                                         program.at(e.args[0]).index == program.illumination);
        if (calls_illumination) return;
      }
      tally(s);
    });
  }
  return out;
}

}  // namespace phongc::graph
