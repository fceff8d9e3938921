#pragma once
// How long repeated device work took, for benchmarks: the probe's
// dispatches (run.h) and the renderer's draws (render.h).
#include <string>
#include <vector>

namespace phongc {

struct DeviceTiming {
  std::vector<double> seconds;  // One per timed repetition, in order.
  std::string clock;            // "gpu timestamps" or "host wall clock".
};

}  // namespace phongc
