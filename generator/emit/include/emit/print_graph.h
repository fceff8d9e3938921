#pragma once
// GLSL from the operation graph (graph/graph.h): each function as it is
// written in generated/, every expression printed from its operations.
#include <string>

#include "emit/glsl_literal.h"
#include "graph/graph.h"

namespace phongc {

// The GLSL type a literal of `width` is written for.
LiteralType literal_type(graph::Width width);

// The functions functions[first, last) of `program`, each after its comment,
// separated by blank lines.
std::string print_functions(const graph::Program& program, std::size_t first, std::size_t last);

}  // namespace phongc
