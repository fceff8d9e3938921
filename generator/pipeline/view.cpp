#include "pipeline/view.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/matrix.h"
#include "mesh/framing.h"

namespace phongc {
namespace {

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
  return {s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0, -dot(s, eye), -dot(u, eye), dot(f, eye), 1};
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

}  // namespace phongc
