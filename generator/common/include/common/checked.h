#pragma once
// Size arithmetic on values an input file chose: a sum or product that
// would wrap is absent, never a small number that passes a bounds check.
#include <cstddef>
#include <optional>

namespace phongc {

inline std::optional<std::size_t> checked_add(std::size_t a, std::size_t b) {
  std::size_t sum = 0;
  if (__builtin_add_overflow(a, b, &sum)) return std::nullopt;
  return sum;
}

inline std::optional<std::size_t> checked_mul(std::size_t a, std::size_t b) {
  std::size_t product = 0;
  if (__builtin_mul_overflow(a, b, &product)) return std::nullopt;
  return product;
}

// Whether `count` elements of `element` bytes, `stride` apart from byte
// `offset`, all lie inside the first `size` bytes: offset + (count - 1) *
// stride + element <= size, computed without wrapping. No elements always fit.
inline bool elements_fit(std::size_t offset, std::size_t count, std::size_t stride, std::size_t element,
                         std::size_t size) {
  if (count == 0) return offset <= size;
  const auto span = checked_mul(count - 1, stride);
  const auto last = span ? checked_add(offset, *span) : std::nullopt;
  const auto end = last ? checked_add(*last, element) : std::nullopt;
  return end && *end <= size;
}

}  // namespace phongc
