// The samples loader: any bytes give a SampleSet or located diagnostics.
#include "fuzz.h"
#include "load/load.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  phongc::fuzz::accepted(phongc::load_samples(phongc::fuzz::text(data, size), "fuzz.json"),
                         "load_samples failed without a diagnostic");
  return 0;
}
