// The scene loader: any bytes give a Scene or located diagnostics.
#include "fuzz.h"
#include "load/load.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  phongc::fuzz::accepted(phongc::load_scene(phongc::fuzz::text(data, size), "fuzz.json"),
                         "load_scene failed without a diagnostic");
  return 0;
}
