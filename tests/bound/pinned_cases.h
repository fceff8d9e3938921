#pragma once
// The error bounds pinned in tests/bound/pinned_bounds.txt: every example
// scene and a fixed set of random scenes, in every tier, under every option
// that changes the operation graph, each case printed exactly. Shared by the
// test that compares them (pinned_bounds_test.cpp) and the program that
// writes the file (pin_bounds.cpp), so the two cannot drift apart.
#include <string>
#include <vector>

namespace phongc::test {

// One case: its name ("studio fp16 power=stable") and its text.
//   case NAME samples=N digest=D
//   max A B C
//   I A B C        (a subset of the samples, see pinned_cases.cpp)
// D is FNV-1a 64 over every sample's line, so the digest pins every bound
// and the listed lines show which moved. Every figure is printf's %a: exact.
struct PinnedCase {
  std::string name;
  std::string text;
};

std::vector<PinnedCase> pinned_cases();

// The whole file: a header comment, then every case's text.
std::string pinned_file(const std::vector<PinnedCase>& cases);

// The cases of a file's text, by name (the header skipped).
std::vector<PinnedCase> parse_pinned_file(const std::string& text);

}  // namespace phongc::test
