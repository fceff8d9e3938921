#include "pipeline/render_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <numbers>

#include "bound/bound.h"
#include "common/matrix.h"
#include "mesh/framing.h"
#include "reference/oracle.h"
#include "values/values.h"

namespace phongc {
namespace {

namespace si = shader_interface;
using Vec = std::array<double, 3>;
using Matrix = Matrix4;  // Column-major: m[column * 4 + row].

Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec scaled(const Vec& v, double s) { return {v[0] * s, v[1] * s, v[2] * s}; }
Vec normalized(const Vec& v) { return scaled(v, 1 / std::sqrt(dot(v, v))); }

// Right-handed: the eye looks down its -z.
Matrix look_at(const Vec& eye, const Vec& centre, const Vec& up) {
  const Vec f = normalized(sub(centre, eye));
  const Vec s = normalized(cross(f, up));
  const Vec u = cross(s, f);
  return {s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0,
          -dot(s, eye), -dot(u, eye), dot(f, eye), 1};
}

// For Vulkan's clip space: y down (framebuffer row 0 at the top), depth 0
// at `near` to 1 at `far`.
Matrix perspective(double fov_y, double aspect, double near, double far) {
  const double fy = 1 / std::tan(fov_y / 2);
  Matrix m{};
  m[0] = fy / aspect;
  m[5] = -fy;
  m[10] = far / (near - far);
  m[11] = -1;
  m[14] = near * far / (near - far);
  return m;
}

void store(const Matrix& m, float (&out)[16]) {
  for (int i = 0; i < 16; ++i) out[i] = static_cast<float>(m[i]);
}

// The bound of a colour the fp64 tier computed within `bound` of `reference`
// and FragColor (a vec4) rounded to fp32, in whatever direction the device
// rounds: every fp32 value that [reference - bound, reference + bound] can
// round to, and 0 for one in the subnormal range (a flush), lies within it.
double bound_after_float_rounding(double reference, double bound) {
  const double low = std::nextafter(reference - bound, -HUGE_VAL);
  const double high = std::nextafter(reference + bound, HUGE_VAL);
  double down = static_cast<float>(low);
  if (down > low) down = std::nextafter(static_cast<float>(low), -HUGE_VALF);
  double up = static_cast<float>(high);
  if (up < high) up = std::nextafter(static_cast<float>(high), HUGE_VALF);
  if (low < FLT_MIN) down = std::min(down, 0.0);
  if (high > -FLT_MIN) up = std::max(up, 0.0);
  return std::max(reference - down, up - reference);
}

}  // namespace

View view_for(const Vec3& camera, const Mesh& mesh, const RenderSettings& settings) {
  View v;
  const BoundingSphere bounds = bounding_sphere(mesh);
  Matrix model{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  Matrix normal = model;
  v.centre = bounds.centre;
  v.radius = bounds.radius;
  if (settings.fit_to_unit_sphere && bounds.radius > 0) {
    v.model_scale = 1 / bounds.radius;
    v.model_offset = scaled(bounds.centre, -1);
    for (int i = 0; i < 3; ++i) {
      model[i * 5] = v.model_scale;
      model[12 + i] = -bounds.centre[i] * v.model_scale;
      normal[i * 5] = bounds.radius;  // The inverse transpose of the scale.
    }
    v.centre = {0, 0, 0};
    v.radius = 1;
  }
  v.vertical_fov_degrees = settings.vertical_fov_degrees;
  const double fov_y = settings.vertical_fov_degrees * std::numbers::pi / 180;
  const double aspect = static_cast<double>(settings.width) / settings.height;
  const double narrower = std::min(fov_y, 2 * std::atan(std::tan(fov_y / 2) * aspect));
  v.fit_distance = std::max(v.radius, 1e-30) / std::sin(narrower / 2) * 1.1;
  Vec direction = sub({camera[0], camera[1], camera[2]}, v.centre);
  const double distance = std::sqrt(dot(direction, direction));
  direction = distance > 0 ? scaled(direction, 1 / distance) : Vec{0, 0, 1};
  const double eye_distance = std::max(distance, v.fit_distance);
  for (int i = 0; i < 3; ++i) v.eye[i] = v.centre[i] + direction[i] * eye_distance;
  // On the vertical through the centre, +y cannot be up.
  const Vec y{0, 1, 0};
  const Vec c = cross(direction, y);
  v.up = std::sqrt(dot(c, c)) < 1e-6 ? Vec{0, 0, 1} : y;
  v.near = (eye_distance - v.radius) * 0.9;
  v.far = (eye_distance + v.radius) * 1.1;
  v.target = v.centre;
  if (settings.frame_mesh) {
    const Vec eye{camera[0], camera[1], camera[2]};
    const auto framed = frame_mesh(mesh, v.model_scale, v.model_offset, eye, v.centre, v.up, aspect, kFrameMargin);
    if (framed) {
      v.framed = true;
      v.eye = eye;
      for (int i = 0; i < 3; ++i) v.target[i] = eye[i] + framed->forward[i];
      v.vertical_fov_degrees = framed->vertical_fov_degrees;
      v.near = framed->near;
      v.far = framed->far;
    }
  }
  const double projected_fov = v.vertical_fov_degrees * std::numbers::pi / 180;
  const Matrix view_projection =
      multiply(perspective(projected_fov, aspect, v.near, v.far), look_at(v.eye, v.target, v.up));
  store(model, v.transform.model);
  store(normal, v.transform.normal_matrix);
  store(view_projection, v.transform.view_projection);
  return v;
}

RenderTexture checkerboard_texture(std::uint32_t binding) {
  RenderTexture t;
  t.binding = binding;
  t.width = 8;
  t.height = 8;
  for (std::uint32_t j = 0; j < t.height; ++j)
    for (std::uint32_t i = 0; i < t.width; ++i)
      t.texels.push_back({(i + 1) / 8.0f, (j + 1) / 8.0f, (i + j) % 2 == 0 ? 1.0f : 0.25f, 1.0f});
  return t;
}

RenderTexture texture_from_rgba8(std::uint32_t width, std::uint32_t height, const std::vector<std::uint8_t>& rgba) {
  RenderTexture t;
  t.width = width;
  t.height = height;
  t.texels.reserve(std::size_t{width} * height);
  for (std::size_t i = 0; i + 3 < rgba.size() && t.texels.size() < std::size_t{width} * height; i += 4)
    t.texels.push_back({static_cast<float>(rgba[i] / 255.0), static_cast<float>(rgba[i + 1] / 255.0),
                        static_cast<float>(rgba[i + 2] / 255.0), static_cast<float>(rgba[i + 3] / 255.0)});
  return t;
}

std::vector<std::array<std::uint32_t, 2>> nearest_texels(const RenderTexture& texture, std::array<float, 2> uv,
                                                         std::uint32_t sub_texel_bits) {
  const double slack = std::ldexp(1.0, -static_cast<int>(std::min<std::uint32_t>(sub_texel_bits, 30)));
  // The candidate indices along one axis of `size` texels.
  const auto candidates = [slack](float coordinate, std::uint32_t size) {
    const double s = static_cast<double>(coordinate) * size;
    const auto clamp = [size](double i) {
      return static_cast<std::uint32_t>(std::clamp(i, 0.0, static_cast<double>(size - 1)));
    };
    std::vector<std::uint32_t> out{clamp(std::floor(s))};
    const double edge = std::round(s);
    if (std::abs(s - edge) <= slack && edge > 0 && edge < size) {
      const std::uint32_t other = clamp(edge) == out[0] ? clamp(edge - 1) : clamp(edge);
      if (other != out[0]) out.push_back(other);
    }
    return out;
  };
  std::vector<std::array<std::uint32_t, 2>> out;
  for (const std::uint32_t j : candidates(uv[1], texture.height))
    for (const std::uint32_t i : candidates(uv[0], texture.width)) out.push_back({i, j});
  return out;
}

TexelRange linear_texel_range(const RenderTexture& texture, std::array<float, 2> uv, std::uint32_t sub_texel_bits) {
  const double quantum = std::ldexp(1.0, -static_cast<int>(std::min<std::uint32_t>(sub_texel_bits, 30)));
  // Where along one axis of `size` texels the filter may sample: the ends of
  // the window, and each texel centre (an integer here) inside it.
  const auto positions = [quantum](float coordinate, std::uint32_t size) {
    const double x = static_cast<double>(coordinate) * size - 0.5;
    const double slack = quantum + size * std::ldexp(1.0, -22);
    std::vector<double> out{x - slack, x + slack};
    for (double k = std::ceil(x - slack); k < x + slack; ++k) out.push_back(k);
    return out;
  };
  const auto texel = [&texture](double i, double j) -> const std::array<float, 4>& {
    const auto clamp = [](double v, std::uint32_t size) {
      return static_cast<std::size_t>(std::clamp(v, 0.0, static_cast<double>(size - 1)));
    };
    return texture.texels[clamp(j, texture.height) * texture.width + clamp(i, texture.width)];
  };
  std::array<double, 3> low{HUGE_VAL, HUGE_VAL, HUGE_VAL}, high{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  double largest = 0;
  for (const double y : positions(uv[1], texture.height)) {
    for (const double x : positions(uv[0], texture.width)) {
      const double i = std::floor(x), j = std::floor(y), a = x - i, b = y - j;
      const auto &t00 = texel(i, j), &t10 = texel(i + 1, j), &t01 = texel(i, j + 1), &t11 = texel(i + 1, j + 1);
      for (int c = 0; c < 3; ++c) {
        const double v = (1 - b) * ((1 - a) * t00[c] + a * t10[c]) + b * ((1 - a) * t01[c] + a * t11[c]);
        low[c] = std::min(low[c], v);
        high[c] = std::max(high[c], v);
        for (const auto* t : {&t00, &t10, &t01, &t11}) largest = std::max(largest, std::abs(double{(*t)[c]}));
      }
    }
  }
  const double arithmetic = 4 * std::ldexp(largest, -24);
  TexelRange out;
  for (int c = 0; c < 3; ++c) {
    const double lo = low[c] - arithmetic, hi = high[c] + arithmetic;
    out.low[c] = static_cast<float>(lo);
    if (out.low[c] > lo) out.low[c] = std::nextafter(out.low[c], -HUGE_VALF);
    out.high[c] = static_cast<float>(hi);
    if (out.high[c] < hi) out.high[c] = std::nextafter(out.high[c], HUGE_VALF);
  }
  return out;
}

namespace {

// A covered pixel before judging: its inputs, and the samples at which the
// oracle is evaluated: one per nearest texel candidate (the pixel is judged
// by the best), or with a linear filter the two ends of its texel range
// (the pixel is judged against the range between them).
struct Covered {
  PixelCheck pixel;
  std::size_t first_sample = 0;
  std::size_t samples = 1;
  bool range = false;
};

// Every covered pixel (FragColor's alpha 1; the attachments are cleared to
// 0), with its captured inputs, and the samples to evaluate.
std::vector<Covered> covered_pixels(const RenderedImage& image, const RenderTexture* texture,
                                    std::uint32_t sub_texel_bits, std::vector<Sample>& samples) {
  std::vector<Covered> out;
  const auto& color = image.attachments[0];
  for (std::uint32_t y = 0; y < image.height; ++y) {
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const std::size_t at = std::size_t{y} * image.width + x;
      if (color[at][3] != 1.0f) continue;
      Covered c;
      c.pixel.x = x;
      c.pixel.y = y;
      for (int k = 0; k < 3; ++k) {
        c.pixel.color[k] = color[at][k];
        c.pixel.sample.position[k] = image.attachments[1][at][k];
        c.pixel.sample.normal[k] = image.attachments[2][at][k];
      }
      c.first_sample = samples.size();
      if (texture == nullptr) {
        samples.push_back(c.pixel.sample);
      } else {
        c.pixel.uv = std::array<float, 2>{image.attachments[3][at][0], image.attachments[3][at][1]};
        if (texture->filter == TextureFilter::Linear) {
          const TexelRange range = linear_texel_range(*texture, *c.pixel.uv, sub_texel_bits);
          c.range = true;
          c.samples = 2;
          for (const auto& end : {range.low, range.high}) {
            Sample s = c.pixel.sample;
            s.color = end;
            samples.push_back(s);
          }
          out.push_back(c);
          continue;
        }
        const auto texels = nearest_texels(*texture, *c.pixel.uv, sub_texel_bits);
        c.samples = texels.size();
        for (const auto& [i, j] : texels) {
          Sample s = c.pixel.sample;
          const auto& texel = texture->texels[std::size_t{j} * texture->width + i];
          s.color = {texel[0], texel[1], texel[2]};
          samples.push_back(s);
        }
      }
      out.push_back(c);
    }
  }
  return out;
}

// Adds a judged pixel to the verdict.
void summarise(const PixelCheck& p, bool ambiguous, RenderVerification& out) {
  if (ambiguous) ++out.ambiguous_texels;
  (void)judge(p.color, p.reference, p.bound, out.bound);
  out.pixels.push_back(p);
}

// A linearly filtered pixel: the oracle at the two ends of its texel range
// brackets the oracle at whatever texel the filter returned (the output is
// I * C, I >= 0, per channel), and the error there is within the larger of
// the ends' bounds (the bound grows with C).
void judge_range(Covered& c, const std::vector<Sample>& samples, const std::vector<std::array<double, 3>>& reference,
                 const std::vector<std::array<double, 3>>& bounds, bool widen) {
  PixelCheck& p = c.pixel;
  const std::size_t lo = c.first_sample, hi = c.first_sample + 1;
  p.ratio = 0;
  for (int k = 0; k < 3; ++k) {
    const double low = std::min(reference[lo][k], reference[hi][k]);
    const double high = std::max(reference[lo][k], reference[hi][k]);
    p.reference[k] = (low + high) / 2;
    p.bound[k] = (high - low) / 2 + std::max(bounds[lo][k], bounds[hi][k]);
    if (widen) p.bound[k] = bound_after_float_rounding(p.reference[k], p.bound[k]);
    p.ratio = std::max(p.ratio, bound_ratio(std::abs(p.color[k] - p.reference[k]), p.bound[k]));
    p.sample.color[k] = static_cast<float>((double{samples[lo].color[k]} + samples[hi].color[k]) / 2);
  }
}

// Judges each covered pixel by the candidate texel its colour is closest to
// in bound ratio, and sums up. `widen` adds fp32's rounding of FragColor to
// the bound (the fp64 tier computes in double and writes a vec4): then the
// bound is what a colour rounded from within the tier's bound can reach.
void judge(std::vector<Covered>& covered, const std::vector<Sample>& samples,
           const std::vector<std::array<double, 3>>& reference, const std::vector<std::array<double, 3>>& bounds,
           bool widen, RenderVerification& out) {
  for (Covered& c : covered) {
    PixelCheck& p = c.pixel;
    if (c.range) {
      judge_range(c, samples, reference, bounds, widen);
      summarise(p, /*ambiguous=*/false, out);
      continue;
    }
    std::optional<double> best;
    for (std::size_t s = c.first_sample; s < c.first_sample + c.samples; ++s) {
      std::array<double, 3> bound = bounds[s];
      double ratio = 0;
      for (int k = 0; k < 3; ++k) {
        if (widen) bound[k] = bound_after_float_rounding(reference[s][k], bound[k]);
        ratio = std::max(ratio, bound_ratio(std::abs(p.color[k] - reference[s][k]), bound[k]));
      }
      if (best && !(ratio < *best)) continue;
      best = ratio;
      p.ratio = ratio;
      p.reference = reference[s];
      p.bound = bound;
      p.sample.color = samples[s].color;
    }
    summarise(p, c.samples > 1, out);
  }
}

}  // namespace

Result<RenderJob> render_job(const Scene& scene, const Plan& plan, const Mesh& mesh, const RenderSettings& settings,
                             const GraphicsShaders& shaders, FragmentVariant variant) {
  const bool textured = plan.takes_texel();
  if (textured && mesh.uvs.empty()) {
    // The built-in meshes have uvs: this is a mesh file, and names it.
    return make<diag::MeshUnusable>(fmt::format("'{}' has no texture coordinates, which the scene's texture needs",
                                                mesh.name),
                                    "a mesh with uvs (vt in OBJ, TEXCOORD_0 in glTF)")
        .in(mesh.name);
  }
  RenderJob job;
  job.vertex_spirv = shaders.vertex.spirv;
  job.fragment_spirv = shaders.fragment.spirv;
  job.captures = variant == FragmentVariant::Plain ? 0 : textured ? 3 : 2;
  job.mesh = &mesh;
  job.uv = textured;
  job.width = settings.width;
  job.height = settings.height;
  if (!plan.block.empty()) {
    auto packed = pack_values(plan.block, scene);
    if (!packed) return packed.errors();
    job.values = std::move(*packed);
  }
  if (textured) {
    job.texture = settings.texture ? *settings.texture : checkerboard_texture(plan.texture_binding);
    job.texture->binding = plan.texture_binding;
    job.texture->filter = settings.filter;
  }
  job.transform = view_for(scene.camera, mesh, settings).transform;
  return job;
}

Result<RenderVerification> render_and_verify(const Scene& scene, const Plan& plan, const Mesh& mesh,
                                             const RenderSettings& settings, Renderer& renderer,
                                             const BuildOptions& options) {
  auto shaders = build_graphics_shaders(plan, options, FragmentVariant::Capture);
  if (!shaders) return shaders.errors();
  return render_and_verify(scene, plan, mesh, settings, renderer, *shaders);
}

Result<RenderVerification> render_and_verify(const Scene& scene, const Plan& plan, const Mesh& mesh,
                                             const RenderSettings& settings, Renderer& renderer,
                                             const GraphicsShaders& shaders) {
  auto job = render_job(scene, plan, mesh, settings, shaders, FragmentVariant::Capture);
  if (!job) return job.errors();
  const bool textured = job->texture.has_value();
  RenderVerification out;
  out.view = view_for(scene.camera, mesh, settings);
  auto image = renderer.render(*job);
  if (!image) return image.errors();

  out.device = renderer.device_name();
  out.pipeline_creation = image->pipeline_creation;
  out.precision = plan.precision;
  out.width = settings.width;
  out.height = settings.height;
  out.textured = textured;
  if (job->texture) out.filter = job->texture->filter;
  std::vector<Sample> samples;
  auto covered = covered_pixels(*image, job->texture ? &*job->texture : nullptr, renderer.sub_texel_precision_bits(),
                                samples);
  const Scene held = held_by(scene, plan);
  const auto reference = reference::oracle_colors(held, samples);
  // The graph the fragment shader was printed from.
  const auto bounds = error_bounds(*program_of(shaders.fragment, plan), held, samples);
  judge(covered, samples, reference, bounds, plan.precision == Precision::Fp64, out);
  return out;
}

}  // namespace phongc
