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
  for (Precision p : kPrecisions)
    if (name(p) == text) return p;
  return std::nullopt;
}

std::vector<std::string> precision_names() {
  std::vector<std::string> out;
  for (Precision p : kPrecisions) out.emplace_back(name(p));
  return out;
}

}  // namespace phongc
