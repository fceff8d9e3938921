#pragma once
// One Vulkan device for a whole test binary: opening it is the slow part.
#include <gtest/gtest.h>

#include <cstdlib>

#include "run/run.h"

namespace phongc::test {

inline ProbeRunner& runner() {
  // Validated when ctest says so (PHONGC_VALIDATION=1, tests/CMakeLists.txt).
  static auto opened = ProbeRunner::open();
  if (!opened) {
    ADD_FAILURE() << format(opened.errors());
    std::abort();
  }
  return **opened;
}

}  // namespace phongc::test
