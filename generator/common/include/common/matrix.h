#pragma once
// 4x4 double matrices, column-major (m[column * 4 + row]) as glTF stores them
// and GLSL's mat4 reads them: the one product the mesh loader (node
// transforms) and the renderer's view (projection * view) both need.
#include <array>

namespace phongc {

using Matrix4 = std::array<double, 16>;

inline constexpr Matrix4 kIdentity4{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

// a * b.
inline Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
  Matrix4 m{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) m[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
  return m;
}

}  // namespace phongc
