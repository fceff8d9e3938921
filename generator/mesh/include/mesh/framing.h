#pragma once
// Framing a mesh from a camera that must not move (`render --fov auto`): the
// lighting's V comes from the scene's camera, so the picture is truest from
// exactly there; only where the camera looks and how wide may change.
#include <array>
#include <optional>

#include "mesh/mesh.h"

namespace phongc {

// Wider than this a perspective stretches the picture's edges beyond use:
// framing gives up (the camera is too close to the mesh, or inside it).
inline constexpr double kMaxFramedFovDegrees = 120;
// Narrower than this the mesh is no more than a point: the field of view
// stops here.
inline constexpr double kMinFramedFovDegrees = 0.01;

struct Framing {
  std::array<double, 3> forward{};  // Unit: the direction the eye looks in.
  double vertical_fov_degrees = 0;
  double near = 0, far = 0;  // The mesh's depth range along `forward`, 10% to spare.
};

// The view from `eye` of `mesh`, its positions p taken to world space as
// scale * (p + offset): the look direction turned from `target` (with `up`
// as the picture's up) until the vertices' extent in the picture is centred
// (a few rounds of re-aiming at the middle of their extent, in the image
// plane's tangents), and the vertical field of view at which that extent
// fills the picture's limiting side, `margin` (0.05: 5%) of its half-width
// to spare on each side. `aspect` is width / height. None when a vertex is
// not in front of the eye, `up` is along the look direction, or the field
// of view would exceed kMaxFramedFovDegrees.
std::optional<Framing> frame_mesh(const Mesh& mesh, double scale, const std::array<double, 3>& offset,
                                  const std::array<double, 3>& eye, const std::array<double, 3>& target,
                                  const std::array<double, 3>& up, double aspect, double margin);

}  // namespace phongc
