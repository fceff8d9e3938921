#pragma once
// The arithmetic a shader computes in (`--precision`, the scene's "precision").
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phongc {

enum class Precision {
  Fp16,  // Directions, dot products and the specular power in float16; sums and constants in fp32.
  Fp32,
  Fp64,  // Everything in double, constants baked from the scene's doubles.
};

inline constexpr Precision kPrecisions[] = {Precision::Fp16, Precision::Fp32, Precision::Fp64};

std::string_view name(Precision precision);                       // "fp16", "fp32", "fp64"
std::optional<Precision> parse_precision(std::string_view text);  // name()'s inverse
std::vector<std::string> precision_names();                       // Each name(), in kPrecisions' order.

}  // namespace phongc
