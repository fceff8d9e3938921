#pragma once
// The shader users ship, run through a real graphics pipeline and checked
// pixel by pixel: build the scene's vertex shader and the capture variant of
// its fragment shader, draw a mesh with them (run/render.h), then evaluate
// the 113-bit oracle and the propagated bound (bound/bound.h) at exactly the
// inputs each covered pixel's fragment shader received (its captured
// position and normal, and the texel its captured uv selects), as verify()
// does for the probe's samples.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analyse/plan.h"
#include "common/diagnostic.h"
#include "common/shader_interface.h"
#include "mesh/mesh.h"
#include "pipeline/pipeline.h"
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
  double model_scale = 1;                 // World = model_scale * (object + model_offset).
  std::array<double, 3> model_offset{};
  bool framed = false;                    // RenderSettings::frame_mesh succeeded.
  std::array<double, 3> target{};         // Where the eye looks: `centre` unless framed.
};
// With RenderSettings::frame_mesh: `framed`, the eye the camera, `target`
// where it looks and the framing's field of view, near and far.
View view_for(const Vec3& camera, const Mesh& mesh, const RenderSettings& settings);
// The margin frame_mesh leaves: 5% of the mesh's half-extent on each side.
inline constexpr double kFrameMargin = 0.05;

// The texture bound where the shader samples one: 8 x 8 texels, each a
// distinct colour exactly representable in fp16 and fp32: texel (i, j) is
// ((i + 1) / 8, (j + 1) / 8, 1 or 1/4 in a checkerboard, 1).
RenderTexture checkerboard_texture(std::uint32_t binding);

// An 8-bit RGBA image (rows from the top: row 0 at v = 0) as the texture:
// each channel c becomes the float nearest c / 255, as a UNORM texture
// would read it (no sRGB decoding), and is bound as RGBA32F, so the shader
// receives exactly the values the reference is given.
RenderTexture texture_from_rgba8(std::uint32_t width, std::uint32_t height, const std::vector<std::uint8_t>& rgba);

// The texels Vulkan's nearest rule may select for `uv`: i = floor(u * width),
// j = floor(v * height), each clamped to the texture (clamp-to-edge). Where
// u * width (or v * height) lies within 2^-sub_texel_bits of an inner texel
// edge, the device's rounding of the coordinate may select either
// neighbour: both are returned (up to four in a corner), the first the
// exact rule's.
std::vector<std::array<std::uint32_t, 2>> nearest_texels(const RenderTexture& texture, std::array<float, 2> uv,
                                                         std::uint32_t sub_texel_bits);

// The colours Vulkan's linear filter may return for `uv`, per channel: the
// bilinear value at (u * width - 1/2, v * height - 1/2) (texels clamped to
// the edge) wherever the device's quantisation puts the coordinate, i.e.
// anywhere within 2^-sub_texel_bits of a texel (plus the fp32 rounding of
// u * width), over which the piecewise bilinear value is extreme at the
// corners of that box and where it crosses texel centres; widened by 4 fp32
// ulps of the largest of those texels for the filter's own arithmetic,
// which Vulkan leaves to the implementation. `low` is rounded down and
// `high` up to floats, so the exact range lies inside.
struct TexelRange {
  std::array<float, 3> low{}, high{};
};
TexelRange linear_texel_range(const RenderTexture& texture, std::array<float, 2> uv, std::uint32_t sub_texel_bits);

struct PixelCheck {
  std::uint32_t x = 0, y = 0;  // y = 0 at the top.
  Sample sample;               // The fragment shader's inputs: v_position, v_normal, the texel (when sampled).
  std::optional<std::array<float, 2>> uv;  // v_uv, with a texture.
  std::array<double, 3> color{};           // FragColor as rendered, before any clamping.
  // The oracle at the sample, and its bound per channel. With a linear
  // filter: the middle of the oracle's range over the texel range (the
  // output is I * C with I >= 0, so the range's ends give its ends), and
  // the bound is half that range plus the larger of the two ends' bounds.
  std::array<double, 3> reference{};
  std::array<double, 3> bound{};
  double ratio = 0;                        // The largest error / bound of its channels.
  bool inside_bound() const { return ratio <= 1; }  // NaN is outside.
};

struct RenderVerification {
  std::string device;
  Precision precision = Precision::Fp32;
  std::uint32_t width = 0, height = 0;
  View view;
  bool textured = false;              // A texture was bound and sampled.
  std::vector<PixelCheck> pixels;     // Covered pixels only, row by row from the top.
  BoundVerdict bound;                 // Every covered pixel judged against its bound (compare/verdict.h).
  std::size_t ambiguous_texels = 0;   // Nearest: pixels whose uv lies on a texel edge (judged by the better neighbour).
  TextureFilter filter = TextureFilter::Nearest;
  PipelineCreation pipeline_creation;  // The draw's graphics pipeline.

  bool passed() const { return bound.passed(); }
};

// The draw of `mesh` with `shaders` (their fragment shader of `variant`) for
// `plan`: the attributes and captures the variant needs, the values block
// packed from `scene`, the texture where the plan samples one (the
// settings' or the checkerboard, at the plan's binding, with the settings'
// filter), the view of view_for. What render_and_verify draws, and what a
// benchmark times with the plain variant.
Result<RenderJob> render_job(const Scene& scene, const Plan& plan, const Mesh& mesh, const RenderSettings& settings,
                             const GraphicsShaders& shaders, FragmentVariant variant);

// Builds the scene's graphics shaders (the capture variant), renders `mesh`
// and checks every covered pixel. `scene` is the plan's source, or for
// run-time values the effective scene that fills the block (as verify()).
// A textured plan needs a mesh with uvs (MeshUnusable otherwise).
Result<RenderVerification> render_and_verify(const Scene& scene, const Plan& plan, const Mesh& mesh,
                                             const RenderSettings& settings, Renderer& renderer,
                                             const BuildOptions& options);

// The same with shaders the caller built: `shaders.fragment` must write the
// capture outputs of common/shader_interface.h (a test's deliberately wrong
// shader, say).
Result<RenderVerification> render_and_verify(const Scene& scene, const Plan& plan, const Mesh& mesh,
                                             const RenderSettings& settings, Renderer& renderer,
                                             const GraphicsShaders& shaders);

}  // namespace phongc
