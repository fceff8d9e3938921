#pragma once
// One renderer for a whole test binary: opening the device is the slow part.
#include <gtest/gtest.h>

#include <cstdlib>

#include "run/render.h"

namespace phongc::test {

inline Renderer& renderer() {
  // Validated when ctest says so (PHONGC_VALIDATION=1, tests/CMakeLists.txt).
  static auto opened = Renderer::open();
  if (!opened) {
    ADD_FAILURE() << format(opened.errors());
    std::abort();
  }
  return **opened;
}

}  // namespace phongc::test
