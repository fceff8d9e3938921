#include <cmath>
#include <numbers>

#include "mesh/mesh.h"

namespace phongc {

Mesh uv_sphere(int stacks, int slices) {
  Mesh mesh;
  mesh.name = "sphere";
  const double pi = std::numbers::pi;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = pi * i / stacks;  // From +y.
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2 * pi * j / slices;
      // The poles and the seam exactly: sin(pi) and cos(pi / 2) are not 0 in double.
      const double s = (i == 0 || i == stacks) ? 0.0 : std::sin(theta);
      const double y = i == 0 ? 1.0 : i == stacks ? -1.0 : std::cos(theta);
      const std::array<float, 3> p{static_cast<float>(s * std::cos(phi)), static_cast<float>(y),
                                   static_cast<float>(-s * std::sin(phi))};
      mesh.positions.push_back(p);
      mesh.normals.push_back(p);
      mesh.uvs.push_back({static_cast<float>(double(j) / slices), static_cast<float>(double(i) / stacks)});
    }
  }
  const auto at = [slices](int i, int j) { return static_cast<std::uint32_t>(i * (slices + 1) + j); };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      // Counter-clockwise seen from outside; one triangle per quad at the poles.
      if (i != 0) mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
      if (i != stacks - 1) mesh.indices.insert(mesh.indices.end(), {at(i, j + 1), at(i + 1, j), at(i + 1, j + 1)});
    }
  }
  return mesh;
}

Mesh floor_quad() {
  Mesh mesh;
  mesh.name = "floor";
  for (const float z : {-2.0f, 2.0f}) {
    for (const float x : {-2.0f, 2.0f}) {
      mesh.positions.push_back({x, -1.0f, z});
      mesh.normals.push_back({0.0f, 1.0f, 0.0f});
      mesh.uvs.push_back({(x + 2.0f) / 4.0f, (z + 2.0f) / 4.0f});
    }
  }
  // Counter-clockwise seen from above (+y).
  mesh.indices = {0, 2, 1, 1, 2, 3};
  return mesh;
}

}  // namespace phongc
