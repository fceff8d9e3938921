// pin_bounds: writes tests/bound/pinned_bounds.txt, the bounds
// pinned_bounds_test.cpp compares byte for byte (pinned_cases.h says what
// they are). Run from the build directory:
//
//   tests/bound/pin_bounds > ../tests/bound/pinned_bounds.txt
//
// only where a bound is meant to change (a precision figure, a new operation
// of the graph), never to make the test pass after a change meant to keep
// every bound: that is what the test is for.
#include <cstdio>

#include "bound/pinned_cases.h"

int main() {
  const std::string text = phongc::test::pinned_file(phongc::test::pinned_cases());
  return std::fwrite(text.data(), 1, text.size(), stdout) == text.size() ? 0 : 1;
}
