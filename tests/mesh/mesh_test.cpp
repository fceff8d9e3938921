// The meshes `phongc render` draws: the built-in sphere and floor, and the
// small files of tests/mesh/data read through tinyobjloader and tinygltf.
#include "mesh/mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "support/temp_dir.h"

namespace phongc {
namespace {

const std::filesystem::path kData = std::filesystem::path(PHONGC_SOURCE_DIR) / "tests" / "mesh" / "data";

std::array<double, 3> face_normal(const Mesh& m, std::size_t t) {
  const auto& a = m.positions[m.indices[3 * t]];
  const auto& b = m.positions[m.indices[3 * t + 1]];
  const auto& c = m.positions[m.indices[3 * t + 2]];
  const std::array<double, 3> u{double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
  const std::array<double, 3> v{double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}

std::filesystem::path write_file(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  const auto path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(Mesh, TheSphereIsAUnitSphereFacingOutwards) {
  const Mesh m = uv_sphere();
  ASSERT_FALSE(m.indices.empty());
  EXPECT_EQ(m.normals.size(), m.positions.size());
  EXPECT_EQ(m.uvs.size(), m.positions.size());
  EXPECT_EQ(m.indices.size() % 3, 0u);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const auto& p = m.positions[i];
    EXPECT_NEAR(std::hypot(p[0], p[1], p[2]), 1.0, 1e-6);
    EXPECT_EQ(m.normals[i], p);
    EXPECT_GE(m.uvs[i][0], 0.0f);
    EXPECT_LE(m.uvs[i][0], 1.0f);
    EXPECT_GE(m.uvs[i][1], 0.0f);
    EXPECT_LE(m.uvs[i][1], 1.0f);
  }
  for (std::size_t t = 0; t < m.triangles(); ++t) {
    const auto n = face_normal(m, t);
    const auto& a = m.positions[m.indices[3 * t]];
    // Counter-clockwise seen from outside, none degenerate.
    EXPECT_GT(n[0] * a[0] + n[1] * a[1] + n[2] * a[2], 0) << "triangle " << t;
  }
  const BoundingSphere b = bounding_sphere(m);
  EXPECT_NEAR(b.radius, 1.0, 1e-6);
  for (const double c : b.centre) EXPECT_NEAR(c, 0.0, 1e-6);
}

TEST(Mesh, TheFloorLiesUnderTheSphere) {
  const Mesh m = floor_quad();
  EXPECT_EQ(m.triangles(), 2u);
  for (const auto& p : m.positions) EXPECT_EQ(p[1], -1.0f);
  for (const auto& n : m.normals) EXPECT_EQ(n, (std::array<float, 3>{0, 1, 0}));
  for (std::size_t t = 0; t < m.triangles(); ++t) EXPECT_GT(face_normal(m, t)[1], 0);
  EXPECT_EQ(m.uvs.front(), (std::array<float, 2>{0, 0}));
  EXPECT_EQ(m.uvs.back(), (std::array<float, 2>{1, 1}));
}

TEST(Mesh, ObjWithNormalsAndUvs) {
  auto m = load_mesh_file(kData / "cube.obj");
  ASSERT_TRUE(m.ok()) << format(m.errors());
  EXPECT_EQ(m->triangles(), 12u);     // Six quads, triangulated.
  EXPECT_EQ(m->positions.size(), 24u);  // Four corners per face: distinct normals.
  ASSERT_EQ(m->uvs.size(), m->positions.size());
  for (std::size_t t = 0; t < m->triangles(); ++t) {
    // Each face's normal is the one the file gives its corners.
    const auto n = face_normal(*m, t);
    const auto& given = m->normals[m->indices[3 * t]];
    EXPECT_GT(n[0] * given[0] + n[1] * given[1] + n[2] * given[2], 0) << "triangle " << t;
  }
  const BoundingSphere b = bounding_sphere(*m);
  EXPECT_DOUBLE_EQ(b.centre[0], 3);
  EXPECT_DOUBLE_EQ(b.radius, std::sqrt(3.0));
}

TEST(Mesh, ObjWithoutNormalsGetsThemComputed) {
  auto m = load_mesh_file(kData / "tetrahedron.obj");
  ASSERT_TRUE(m.ok()) << format(m.errors());
  EXPECT_EQ(m->triangles(), 4u);
  EXPECT_TRUE(m->uvs.empty());
  // A regular tetrahedron centred at the origin: each vertex normal points
  // along its position.
  for (std::size_t i = 0; i < m->positions.size(); ++i) {
    const auto& p = m->positions[i];
    const auto& n = m->normals[i];
    EXPECT_NEAR(n[0], p[0] / std::sqrt(3.0f), 1e-6) << i;
    EXPECT_NEAR(n[1], p[1] / std::sqrt(3.0f), 1e-6) << i;
    EXPECT_NEAR(n[2], p[2] / std::sqrt(3.0f), 1e-6) << i;
  }
}

TEST(Mesh, GltfWithNodeTransforms) {
  auto m = load_mesh_file(kData / "quad.gltf");
  ASSERT_TRUE(m.ok()) << format(m.errors());
  ASSERT_EQ(m->positions.size(), 4u);
  EXPECT_EQ(m->triangles(), 2u);
  // Object (-0.5..0.5) scaled by 2 in its node, moved by 1 in x by its parent.
  EXPECT_EQ(m->positions[0], (std::array<float, 3>{0, -1, 0}));
  EXPECT_EQ(m->positions[2], (std::array<float, 3>{2, 1, 0}));
  for (const auto& n : m->normals) {
    EXPECT_EQ(n[0], 0.0f);
    EXPECT_EQ(n[1], 0.0f);
    EXPECT_GT(n[2], 0.0f);
  }
  ASSERT_EQ(m->uvs.size(), 4u);
  EXPECT_EQ(m->uvs[1], (std::array<float, 2>{1, 1}));
}

TEST(Mesh, RefusalsAreInputErrorsNamingTheFile) {
  struct Case {
    std::string name, text;
    std::uint16_t id;
    std::string words;
  };
  const std::vector<Case> cases{
      {"no_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", diag::MeshUnusable::def.id, "has no triangles"},
      {"bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", diag::MeshUnusable::def.id, "names vertex 9 of its 3"},
      {"bad_normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n", diag::MeshUnusable::def.id,
       "names normal 2 of its 1"},
      {"nan.obj", "v 0 0 0\nv 1 0 1e40\nv 0 1 0\nf 1 2 3\n", diag::MeshUnusable::def.id, "not a finite"},
      {"no_mesh.gltf", "{\"asset\": {\"version\": \"2.0\"}}", diag::MeshUnusable::def.id, "has no triangles"},
      {"not_json.gltf", "{ this is not json", diag::MeshParseFailed::def.id, "cannot load the mesh"},
      {"mesh.stl", "solid x\n", diag::UnknownMeshFormat::def.id, "allowed: sphere, floor"},
  };
  const testing_support::TempDir temp;
  for (const Case& c : cases) {
    const auto path = write_file(temp.path(), c.name, c.text);
    auto m = load_mesh_file(path);
    ASSERT_FALSE(m.ok()) << c.name;
    EXPECT_EQ(m.errors()[0].id, c.id) << c.name << ": " << format(m.errors());
    EXPECT_EQ(exit_status(m.errors()), 2) << c.name;
    EXPECT_NE(format(m.errors()).find(c.words), std::string::npos) << c.name << ": " << format(m.errors());
    if (c.id != diag::UnknownMeshFormat::def.id) {
      EXPECT_EQ(m.errors()[0].file, path.string()) << c.name;
    }
  }
  auto missing = load_mesh_file(kData / "no_such_mesh.obj");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.errors()[0].id, diag::CannotReadInput::def.id);
}

}  // namespace
}  // namespace phongc
