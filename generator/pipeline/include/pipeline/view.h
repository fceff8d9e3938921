#pragma once
// How a render sees its mesh: the settings of a draw, and the camera maths
// (look-at, Vulkan's perspective, the framing of a mesh file) that give the
// transform block's matrices.
#include <array>
#include <cstdint>
#include <optional>

#include "common/shader_interface.h"
#include "mesh/mesh.h"
#include "run/render.h"
#include "scene/scene.h"

namespace phongc {

struct RenderSettings {
  std::uint32_t width = 256;
  std::uint32_t height = 256;
  // Scale and translate the mesh so that its bounding sphere is the unit
  // sphere at the origin, where the built-in sphere is (for mesh files,
  // whose units are their own); otherwise the model matrix is the identity.
  bool fit_to_unit_sphere = false;
  double vertical_fov_degrees = 45;
  // Instead of `vertical_fov_degrees` and the pulled-back eye: the eye at the
  // scene's camera exactly, turned and narrowed to frame the mesh
  // (mesh/framing.h, kFrameMargin to spare); where that fails (the camera too
  // close), as without it.
  bool frame_mesh = false;
  // The texture a textured shader samples; none: checkerboard_texture().
  // Its binding is set to the plan's, its filter to `filter`.
  std::optional<RenderTexture> texture;
  TextureFilter filter = TextureFilter::Nearest;
};

// How the mesh is seen: the transform block's matrices and what they came
// from. The eye is the scene's camera, pulled back from the mesh's centre
// along the same line when it is closer than `fit_distance` (where the
// bounding sphere fills the narrower field of view, with 10% to spare), and
// looks at the centre with +y up (+z when it lies on the vertical through
// the centre). Near and far enclose the bounding sphere. The lighting's V
// still comes from the scene's camera.
struct View {
  shader_interface::Transform transform{};
  std::array<double, 3> eye{}, centre{}, up{};
  double radius = 0;  // Of the bounding sphere, in world space.
  double fit_distance = 0;
  double near = 0, far = 0;
  double vertical_fov_degrees = 0;
  double model_scale = 1;  // World = model_scale * (object + model_offset).
  std::array<double, 3> model_offset{};
  bool framed = false;             // RenderSettings::frame_mesh succeeded.
  std::array<double, 3> target{};  // Where the eye looks: `centre` unless framed.
};
// With RenderSettings::frame_mesh: `framed`, the eye the camera, `target`
// where it looks and the framing's field of view, near and far.
View view_for(const Vec3& camera, const Mesh& mesh, const RenderSettings& settings);
// The margin frame_mesh leaves: 5% of the mesh's half-extent on each side.
inline constexpr double kFrameMargin = 0.05;

}  // namespace phongc
