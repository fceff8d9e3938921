#pragma once
// Finding a function or a named statement in a lowered program, for tests
// that read or edit the operation graph.
#include <stdexcept>
#include <string_view>

#include "graph/graph.h"

namespace phongc::test {

inline const graph::Function& function_named(const graph::Program& p, std::string_view name) {
  for (const auto& f : p.functions)
    if (f.name == name) return f;
  throw std::runtime_error("no function " + std::string(name));
}

inline bool has_function(const graph::Program& p, std::string_view name) {
  for (const auto& f : p.functions)
    if (f.name == name) return true;
  return false;
}

// The first statement named `name` in `body`, nested ones included.
inline const graph::Statement* find_statement(const std::vector<graph::Statement>& body, std::string_view name) {
  for (const auto& s : body) {
    if (s.name == name && s.kind == graph::Statement::Kind::Let) return &s;
    if (const auto* inner = find_statement(s.body, name)) return inner;
  }
  return nullptr;
}

// The value of the Let `name` in function `function`.
inline graph::ExprId let_value(const graph::Program& p, std::string_view function, std::string_view name) {
  const auto* s = find_statement(function_named(p, function).body, name);
  if (!s) throw std::runtime_error("no statement " + std::string(name));
  return s->value;
}

}  // namespace phongc::test
