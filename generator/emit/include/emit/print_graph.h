#pragma once
// GLSL from the operation graph (graph/graph.h): each function as it is
// written in generated/, every expression printed from its operations.
#include <string>

#include "graph/graph.h"

namespace phongc {

// The functions functions[first, last) of `program`, each after its comment,
// separated by blank lines.
std::string print_functions(const graph::Program& program, std::size_t first, std::size_t last);

}  // namespace phongc
