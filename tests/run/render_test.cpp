// The renderer with hand-written shaders on the first Vulkan device (lavapipe
// in CI): coverage, depth, the captured varyings, textures sampled NEAREST,
// the values block, and what it refuses before the driver sees it. Every test runs under the validation
// layer (ctest sets PHONGC_VALIDATION=1), so every draw is also a check
// that the renderer's Vulkan usage is valid.
#include "run/render.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "compile/compile.h"
#include "support/renderer.h"

namespace phongc {
namespace {

const std::string kVertex = R"(#version 450
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(std140, set = 1, binding = 0) uniform PhongcTransform { mat4 model; mat4 normal_matrix; mat4 view_projection; };
layout(location = 0) out vec3 v_position;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec2 v_uv;
void main() {
  vec4 world = model * vec4(a_position, 1.0);
  v_position = world.xyz;
  v_normal = mat3(normal_matrix) * a_normal;
  v_uv = a_uv;
  gl_Position = view_projection * world;
}
)";

// FragColor = the normal; captures: the position and the uv.
const std::string kFragment = R"(#version 450
layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec2 v_uv;
layout(location = 0) out vec4 color;
layout(location = 1) out vec4 position;
layout(location = 2) out vec4 uv;
void main() {
  color = vec4(v_normal, 1.0);
  position = vec4(v_position, 0.0);
  uv = vec4(v_uv, 0.0, 0.0);
}
)";

std::vector<std::uint32_t> compile(const std::string& glsl, ShaderStage stage) {
  auto spirv = compile_glsl(glsl, stage);
  EXPECT_TRUE(spirv.ok()) << (spirv.ok() ? "" : format(spirv.errors()));
  return spirv.ok() ? *spirv : std::vector<std::uint32_t>{};
}

void identity(float (&m)[16]) {
  for (int i = 0; i < 16; ++i) m[i] = i % 5 == 0 ? 1.0f : 0.0f;
}

// A quad in clip space at depth z, normal n, uvs from 0 to 1.
Mesh quad(float x0, float y0, float x1, float y1, float z, std::array<float, 3> n) {
  Mesh m;
  m.positions = {{x0, y0, z}, {x1, y0, z}, {x0, y1, z}, {x1, y1, z}};
  m.normals = {n, n, n, n};
  m.uvs = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  m.indices = {0, 1, 2, 2, 1, 3};
  return m;
}

RenderJob job_for(const Mesh& mesh, const std::string& fragment = kFragment, std::uint32_t captures = 2) {
  RenderJob job;
  job.vertex_spirv = compile(kVertex, ShaderStage::Vertex);
  job.fragment_spirv = compile(fragment, ShaderStage::Fragment);
  job.captures = captures;
  job.mesh = &mesh;
  job.uv = true;
  identity(job.transform.model);
  identity(job.transform.normal_matrix);
  identity(job.transform.view_projection);
  job.width = 16;
  job.height = 8;
  return job;
}

std::string errors_of(const Result<RenderedImage>& r) { return r.ok() ? "" : format(r.errors()); }

TEST(Render, OpensWithGraphicsAndCompute) {
  // Any device with a graphics and compute queue (lavapipe in CI); which one, in the test's report.
  EXPECT_FALSE(test::renderer().device_name().empty());
  RecordProperty("device", test::renderer().device_name());
  EXPECT_GT(test::renderer().sub_texel_precision_bits(), 0u);
}

TEST(Render, AFullViewQuadCoversEveryPixelWithItsInterpolatedInputs) {
  const Mesh mesh = quad(-1, -1, 1, 1, 0.5f, {0, 0, 2});
  auto image = test::renderer().render(job_for(mesh));
  ASSERT_TRUE(image.ok()) << errors_of(image);
  ASSERT_EQ(image->attachments.size(), 3u);
  for (std::uint32_t y = 0; y < 8; ++y) {
    for (std::uint32_t x = 0; x < 16; ++x) {
      const std::size_t at = y * 16 + x;
      EXPECT_EQ(image->attachments[0][at], (std::array<float, 4>{0, 0, 2, 1})) << x << "," << y;
      // Pixel centres: x = (2 (x + 0.5) / 16) - 1; row 0 at the top is y = -1 in clip space.
      const auto& p = image->attachments[1][at];
      EXPECT_NEAR(p[0], (x + 0.5) / 8 - 1, 1e-6);
      EXPECT_NEAR(p[1], (y + 0.5) / 4 - 1, 1e-6);
      EXPECT_EQ(p[2], 0.5f);
      const auto& uv = image->attachments[2][at];
      EXPECT_NEAR(uv[0], (x + 0.5) / 16, 1e-6);
      EXPECT_NEAR(uv[1], (y + 0.5) / 8, 1e-6);
    }
  }
}

// For benchmarks: the draw alone, timed, repeatedly on one prepared frame.
TEST(Render, TimesDrawsOfOnePreparedFrame) {
  const Mesh mesh = quad(-1, -1, 1, 1, 0.5f, {0, 0, 1});
  auto timing = test::renderer().time_draws(job_for(mesh), /*warmup=*/1, /*repetitions=*/3);
  ASSERT_TRUE(timing.ok()) << format(timing.errors());
  ASSERT_EQ(timing->seconds.size(), 3u);
  for (double s : timing->seconds) {
    EXPECT_GT(s, 0);
    EXPECT_LT(s, 10);
  }
  EXPECT_TRUE(timing->clock == "gpu timestamps" || timing->clock == "host wall clock") << timing->clock;
  EXPECT_FALSE(test::renderer().time_draws(job_for(mesh), 0, 0).ok());
  EXPECT_FALSE(test::renderer().time_draws(job_for(mesh), -1, 1).ok());
  // The renderer is still usable.
  EXPECT_TRUE(test::renderer().render(job_for(mesh)).ok());
}

// The graphics pipeline's creation, as run/timing.h states it: the first of
// its stages in the process once, then again; the first-use triangle drawn
// before the frame leaves nothing in it.
TEST(Render, StatesItsGraphicsPipelinesCreation) {
  const Mesh mesh = quad(-1, -1, 1, 1, 0.5f, {0, 0, 3});
  auto first = test::renderer().render(job_for(mesh));
  ASSERT_TRUE(first.ok()) << errors_of(first);
  const PipelineCreation& creation = first->pipeline_creation;
  EXPECT_GT(creation.seconds, 0);
  EXPECT_GE(creation.first_use_seconds, 0);
  EXPECT_TRUE(creation.first_in_process);
  EXPECT_FALSE(creation.from_filled_cache);
  auto timing = test::renderer().time_draws(job_for(mesh), 0, 1);
  ASSERT_TRUE(timing.ok()) << format(timing.errors());
  EXPECT_FALSE(timing->pipeline_creation.first_in_process) << "the same stages, created again";
  EXPECT_GT(timing->pipeline_creation.seconds, 0);
  const Mesh other = quad(-1, -1, 0, 0, 0.5f, {0, 0, 3});
  auto again = test::renderer().render(job_for(other));
  ASSERT_TRUE(again.ok()) << errors_of(again);
  EXPECT_FALSE(again->pipeline_creation.first_in_process) << "another mesh, the same stages";
  // The image is the frame alone: the first-use triangle was drawn into attachments the frame clears.
  std::size_t covered = 0;
  for (const auto& texel : again->attachments[0]) covered += texel[3] == 1.0f ? 1 : 0;
  EXPECT_EQ(covered, 16u * 8u / 4u) << "only the quarter quad's pixels";
}

TEST(Render, UncoveredPixelsStayClearedAndTheNearerSurfaceWins) {
  // The far quad covers the left half, the near one the top half, drawn after.
  Mesh mesh = quad(-1, -1, 0, 1, 0.75f, {1, 0, 0});
  const Mesh near = quad(-1, -1, 1, 0, 0.25f, {0, 1, 0});
  for (std::size_t i = 0; i < near.positions.size(); ++i) {
    mesh.positions.push_back(near.positions[i]);
    mesh.normals.push_back(near.normals[i]);
    mesh.uvs.push_back(near.uvs[i]);
  }
  for (const std::uint32_t i : near.indices) mesh.indices.push_back(i + 4);
  auto image = test::renderer().render(job_for(mesh));
  ASSERT_TRUE(image.ok()) << errors_of(image);
  const auto at = [&](std::uint32_t x, std::uint32_t y) { return image->attachments[0][y * 16 + x]; };
  EXPECT_EQ(at(2, 1), (std::array<float, 4>{0, 1, 0, 1}));   // Both: the near one.
  EXPECT_EQ(at(12, 1), (std::array<float, 4>{0, 1, 0, 1}));  // The near one only.
  EXPECT_EQ(at(2, 6), (std::array<float, 4>{1, 0, 0, 1}));   // The far one only.
  EXPECT_EQ(at(12, 6), (std::array<float, 4>{0, 0, 0, 0}));  // Neither.
  EXPECT_EQ(image->attachments[1][6 * 16 + 12], (std::array<float, 4>{0, 0, 0, 0}));
}

TEST(Render, TexturesAreSampledNearestAndExactly) {
  const std::string fragment = R"(#version 450
layout(location = 2) in vec2 v_uv;
layout(set = 0, binding = 3) uniform sampler2D u_color;
layout(location = 0) out vec4 color;
void main() { color = vec4(texture(u_color, v_uv).rgb, 1.0); }
)";
  const Mesh mesh = quad(-1, -1, 1, 1, 0.5f, {0, 0, 1});
  RenderJob job = job_for(mesh, fragment, 0);
  RenderTexture texture;
  texture.binding = 3;
  texture.width = 4;
  texture.height = 2;
  for (int i = 0; i < 8; ++i) texture.texels.push_back({0.1f * i, 1.0f / (i + 3), 0.7f, 1});
  job.texture = texture;
  auto image = test::renderer().render(job);
  ASSERT_TRUE(image.ok()) << errors_of(image);
  // 16 x 8 pixels over 4 x 2 texels: each pixel centre is well inside a texel.
  for (std::uint32_t y = 0; y < 8; ++y)
    for (std::uint32_t x = 0; x < 16; ++x) {
      const auto& t = texture.texels[(y / 4) * 4 + x / 4];
      EXPECT_EQ(image->attachments[0][y * 16 + x], (std::array<float, 4>{t[0], t[1], t[2], 1})) << x << "," << y;
    }
  // Timed frames upload the texture once, before the first.
  auto timing = test::renderer().time_draws(job, 0, 2);
  ASSERT_TRUE(timing.ok()) << format(timing.errors());
  EXPECT_EQ(timing->seconds.size(), 2u);
}

// LINEAR blends the texels around (u * width - 1/2, v * height - 1/2): a
// pixel centre half-way between two texel centres gets their average.
TEST(Render, LinearFilteringBlendsNeighbouringTexels) {
  const std::string fragment = R"(#version 450
layout(location = 2) in vec2 v_uv;
layout(set = 0, binding = 0) uniform sampler2D u_color;
layout(location = 0) out vec4 color;
void main() { color = vec4(texture(u_color, v_uv).rgb, 1.0); }
)";
  const Mesh mesh = quad(-1, -1, 1, 1, 0.5f, {0, 0, 1});
  RenderJob job = job_for(mesh, fragment, 0);
  job.width = 4;
  job.height = 1;
  RenderTexture texture;
  texture.width = 2;
  texture.height = 1;
  texture.texels = {{0, 0, 0, 1}, {1, 0.5f, 0.25f, 1}};
  texture.filter = TextureFilter::Linear;
  job.texture = texture;
  auto image = test::renderer().render(job);
  ASSERT_TRUE(image.ok()) << errors_of(image);
  // Pixel centres at u = 1/8, 3/8, 5/8, 7/8: the first and last clamp to a
  // texel; the middle two are 1/4 and 3/4 of the way (within 2^-bits).
  const double slack = std::ldexp(1.0, -static_cast<int>(test::renderer().sub_texel_precision_bits()));
  const auto& row = image->attachments[0];
  EXPECT_EQ(row[0][0], 0.0f);
  EXPECT_EQ(row[3][0], 1.0f);
  EXPECT_NEAR(row[1][0], 0.25, slack);
  EXPECT_NEAR(row[2][0], 0.75, slack);
  EXPECT_NEAR(row[2][1], 0.375, slack);
}

TEST(Render, TheValuesBlockIsBoundAtBinding2) {
  const std::string fragment = R"(#version 450
layout(std140, set = 0, binding = 2) uniform PhongcValues { vec4 a; vec4 b; } values;
layout(location = 0) out vec4 color;
void main() { color = vec4(values.a.xyz + values.b.xyz, 1.0); }
)";
  const Mesh mesh = quad(-1, -1, 1, 1, 0.5f, {0, 0, 1});
  RenderJob job = job_for(mesh, fragment, 0);
  const float block[8] = {1, 2, 3, 0, 0.5f, 0.25f, 0.125f, 0};
  job.values.resize(sizeof block);
  std::memcpy(job.values.data(), block, sizeof block);
  auto image = test::renderer().render(job);
  ASSERT_TRUE(image.ok()) << errors_of(image);
  EXPECT_EQ(image->attachments[0][37], (std::array<float, 4>{1.5f, 2.25f, 3.125f, 1}));
}

TEST(Render, ModulesAreCheckedBeforeTheDriverSeesThem) {
  const Mesh mesh = quad(-1, -1, 1, 1, 0.5f, {0, 0, 1});
  struct Case {
    std::string what;
    RenderJob job;
    std::uint16_t id;
    std::string words;
  };
  std::vector<Case> cases;
  {
    RenderJob job = job_for(mesh);
    job.fragment_spirv.resize(3);
    cases.push_back({"truncated", job, diag::GraphicsSpirvInvalid::def.id, "invalid fragment shader SPIR-V"});
  }
  {
    RenderJob job = job_for(mesh);
    job.vertex_spirv = job.fragment_spirv;
    cases.push_back({"fragment as vertex", job, diag::GraphicsSpirvInvalid::def.id, "no Vertex entry point"});
  }
  {
    const std::string fragment = R"(#version 450
layout(std140, set = 0, binding = 5) uniform Extra { vec4 a; };
layout(location = 0) out vec4 color;
void main() { color = vec4(a.xyz, 1.0); }
)";
    cases.push_back({"descriptor outside the layout", job_for(mesh, fragment, 0), diag::GraphicsSpirvInvalid::def.id,
                     "set 0, binding 5 is not in the renderer's layout, which has no descriptors"});
  }
  {
    RenderJob job = job_for(mesh);
    job.mesh = nullptr;
    cases.push_back({"no mesh", job, diag::Misuse::def.id, "needs a mesh"});
  }
  for (const Case& c : cases) {
    auto image = test::renderer().render(c.job);
    ASSERT_FALSE(image.ok()) << c.what;
    EXPECT_EQ(image.errors()[0].id, c.id) << c.what << ": " << errors_of(image);
    EXPECT_NE(errors_of(image).find(c.words), std::string::npos) << c.what << ": " << errors_of(image);
  }
  // The renderer goes on.
  EXPECT_TRUE(test::renderer().render(job_for(mesh)).ok());
}

TEST(Render, ABrokenPipelineFailsWithItsVuid) {
  // The vertex shader reads a_uv, but the job binds no uv attribute: lavapipe
  // draws it anyway (any driver may: it is undefined behaviour); the
  // validation layer says it is invalid.
  auto opened = Renderer::open("", /*validation=*/true);
  ASSERT_TRUE(opened.ok()) << format(opened.errors());
  const Mesh mesh = quad(-1, -1, 1, 1, 0.5f, {0, 0, 1});
  RenderJob job = job_for(mesh);
  job.uv = false;
  auto image = (*opened)->render(job);
  ASSERT_FALSE(image.ok());
  EXPECT_EQ(image.errors()[0].id, diag::ValidationError::def.id) << errors_of(image);
  EXPECT_TRUE((*opened)->render(job_for(mesh)).ok());
}

}  // namespace
}  // namespace phongc
