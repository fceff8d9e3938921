#include "mesh/mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "common/limits.h"
#include "load/read_file.h"

namespace phongc {

std::string_view computed_normals_note(NormalSource source) {
  switch (source) {
    case NormalSource::Given: return "";
    case NormalSource::FaceNormals: return "face normals used (flat shading)";
    case NormalSource::SmoothingGroups:
      return "face normals used, shared within each smoothing group ('s' lines), flat outside them";
    case NormalSource::VertexNormals: return "vertex normals computed (area-weighted, smooth shading)";
  }
  return "";
}

BoundingSphere bounding_sphere(const Mesh& mesh) {
  BoundingSphere sphere;
  if (mesh.positions.empty()) return sphere;
  std::array<double, 3> low = {mesh.positions[0][0], mesh.positions[0][1], mesh.positions[0][2]};
  std::array<double, 3> high = low;
  for (const auto& p : mesh.positions) {
    for (int c = 0; c < 3; ++c) {
      low[c] = std::min<double>(low[c], p[c]);
      high[c] = std::max<double>(high[c], p[c]);
    }
  }
  for (int c = 0; c < 3; ++c) sphere.centre[c] = (low[c] + high[c]) / 2;
  for (const auto& p : mesh.positions) {
    const double r = std::hypot(p[0] - sphere.centre[0], p[1] - sphere.centre[1], p[2] - sphere.centre[2]);
    sphere.radius = std::max(sphere.radius, r);
  }
  return sphere;
}

namespace mesh_detail {

Diagnostic over_limit(const std::string& what, const std::string& limit, const std::string& file) {
  return make<diag::MeshOverLimit>(what, limit).in(file);
}

std::array<double, 3> face_cross(const std::array<float, 3>& a, const std::array<float, 3>& b,
                                 const std::array<float, 3>& c) {
  const std::array<double, 3> u{double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
  const std::array<double, 3> v{double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}

std::array<float, 3> unit_normal(const std::array<double, 3>& sum) {
  const double l = std::hypot(sum[0], sum[1], sum[2]);
  if (!(l > 0) || !std::isfinite(l)) return {0, 0, 0};
  return {float(sum[0] / l), float(sum[1] / l), float(sum[2] / l)};
}

std::vector<std::array<float, 3>> computed_normals(const std::vector<std::array<float, 3>>& positions,
                                                   const std::vector<std::uint32_t>& indices) {
  std::vector<std::array<double, 3>> sums(positions.size(), {0, 0, 0});
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const auto n = face_cross(positions[indices[t]], positions[indices[t + 1]], positions[indices[t + 2]]);
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) sums[indices[t + k]][i] += n[i];
  }
  std::vector<std::array<float, 3>> normals;
  normals.reserve(sums.size());
  for (const auto& s : sums) normals.push_back(unit_normal(s));
  return normals;
}

std::optional<Diagnostic> check_mesh(const Mesh& mesh, const std::string& file) {
  const auto unusable = [&](std::string what, std::string allowed) {
    return make<diag::MeshUnusable>(std::move(what), std::move(allowed)).in(file);
  };
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0)
    return unusable("has no triangles", "at least one triangle");
  if (mesh.positions.size() > kMaxMeshVertices)
    return over_limit(fmt::format("{} vertices", mesh.positions.size()), fmt::format("{} vertices", kMaxMeshVertices),
                      file);
  if (mesh.triangles() > kMaxMeshTriangles)
    return over_limit(fmt::format("{} triangles", mesh.triangles()), fmt::format("{} triangles", kMaxMeshTriangles),
                      file);
  if (mesh.normals.size() != mesh.positions.size() || (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size()))
    return make<diag::Misuse>("a mesh needs one normal (and one uv, if any) per position");
  const auto last = std::max_element(mesh.indices.begin(), mesh.indices.end());
  if (*last >= mesh.positions.size()) {
    return unusable(fmt::format("has the vertex index {} but {} vertices", *last, mesh.positions.size()),
                    "indices below the vertex count");
  }
  const auto finite = [](const auto& v) {
    return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
  };
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!finite(mesh.positions[i]) || !finite(mesh.normals[i]) || (!mesh.uvs.empty() && !finite(mesh.uvs[i])))
      return unusable(fmt::format("vertex {} has a coordinate that is not a finite fp32 number", i),
                      "finite positions, normals and uvs");
  }
  return std::nullopt;
}

}  // namespace mesh_detail

namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

bool known_extension(const std::string& extension) {
  return extension == ".obj" || extension == ".gltf" || extension == ".glb";
}

}  // namespace

Result<Mesh> load_mesh_bytes(const std::string& bytes, const std::filesystem::path& path) {
  const std::string extension = lower_extension(path);
  if (!known_extension(extension)) return make<diag::UnknownMeshFormat>(path.string()).in(path.string());
  if (bytes.size() > kMaxMeshFileBytes) return make<diag::InputTooLarge>(kMaxMeshFileBytes).in(path.string());
  auto mesh = extension == ".obj" ? mesh_detail::load_obj(bytes, path.string())
                                  : mesh_detail::load_gltf(bytes, extension == ".glb", path);
  if (!mesh) return mesh.errors();
  mesh->name = path.string();
  if (auto error = mesh_detail::check_mesh(*mesh, path.string())) return *error;
  return mesh;
}

Result<Mesh> load_mesh_file(const std::filesystem::path& path) {
  // The format first, so that an unknown one is refused before it is read.
  if (!known_extension(lower_extension(path))) return make<diag::UnknownMeshFormat>(path.string()).in(path.string());
  auto bytes = load::read_file(path, kMaxMeshFileBytes);
  if (!bytes) return bytes.errors();
  return load_mesh_bytes(*bytes, path);
}

}  // namespace phongc
