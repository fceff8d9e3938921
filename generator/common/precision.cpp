#include "common/precision.h"

namespace phongc {

std::string_view name(Precision precision) {
  switch (precision) {
    case Precision::Fp16: return "fp16";
    case Precision::Fp32: return "fp32";
    case Precision::Fp64: return "fp64";
  }
  return "fp32";
}

std::optional<Precision> parse_precision(std::string_view text) {
  for (auto p : {Precision::Fp16, Precision::Fp32, Precision::Fp64})
    if (name(p) == text) return p;
  return std::nullopt;
}

}  // namespace phongc
