// The meshes `phongc render` draws: the built-in sphere and floor, and the
// small files of tests/mesh/data read through tinyobjloader and tinygltf.
#include "mesh/mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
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
  EXPECT_EQ(m->triangles(), 12u);       // Six quads, triangulated.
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

TEST(Mesh, ObjWithoutNormalsGetsFaceNormals) {
  auto m = load_mesh_file(kData / "tetrahedron.obj");
  ASSERT_TRUE(m.ok()) << format(m.errors());
  EXPECT_EQ(m->triangles(), 4u);
  EXPECT_TRUE(m->uvs.empty());
  EXPECT_EQ(m->normal_source, NormalSource::FaceNormals);
  EXPECT_EQ(computed_normals_note(m->normal_source), "face normals used (flat shading)");
  // Flat: each face's three corners are its own, with its geometric normal.
  EXPECT_EQ(m->positions.size(), 12u);
  for (std::size_t t = 0; t < m->triangles(); ++t) {
    const auto n = face_normal(*m, t);
    const double length = std::hypot(n[0], n[1], n[2]);
    for (int k = 0; k < 3; ++k) {
      const auto& given = m->normals[m->indices[3 * t + k]];
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(given[c], n[c] / length, 1e-6) << "triangle " << t;
    }
  }
}

TEST(Mesh, ObjFaceNormalsAreSharedWhereFacesAreCoplanar) {
  const testing_support::TempDir temp;
  // A square, triangulated: both halves face +z, so its four corners stay four vertices.
  auto m = load_mesh_file(write_file(temp.path(), "square.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"));
  ASSERT_TRUE(m.ok()) << format(m.errors());
  EXPECT_EQ(m->triangles(), 2u);
  EXPECT_EQ(m->positions.size(), 4u);
  for (const auto& n : m->normals) EXPECT_EQ(n, (std::array<float, 3>{0, 0, 1}));
}

TEST(Mesh, ObjSmoothingGroupsShareNormalsAtEachPosition) {
  const testing_support::TempDir temp;
  std::ifstream in(kData / "tetrahedron.obj");
  const std::string tetrahedron((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto m = load_mesh_file(write_file(temp.path(), "smooth.obj", "s 1\n" + tetrahedron));
  ASSERT_TRUE(m.ok()) << format(m.errors());
  EXPECT_EQ(m->normal_source, NormalSource::SmoothingGroups);
  EXPECT_EQ(m->positions.size(), 4u);
  // A regular tetrahedron centred at the origin: each vertex normal points
  // along its position.
  for (std::size_t i = 0; i < m->positions.size(); ++i) {
    const auto& p = m->positions[i];
    const auto& n = m->normals[i];
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(n[c], p[c] / std::sqrt(3.0f), 1e-6) << i;
  }
  // 's off' ends the group: the faces after it are flat again.
  auto mixed = load_mesh_file(write_file(temp.path(), "mixed.obj",
                                         "v 1 1 1\nv 1 -1 -1\nv -1 1 -1\nv -1 -1 1\n"
                                         "s 1\nf 1 2 3\nf 1 3 4\ns off\nf 1 4 2\nf 2 4 3\n"));
  ASSERT_TRUE(mixed.ok()) << format(mixed.errors());
  EXPECT_EQ(mixed->normal_source, NormalSource::SmoothingGroups);
  EXPECT_EQ(mixed->positions.size(), 4u + 6u) << "the group's four corners, then three for each flat face";
}

TEST(Mesh, AnObjFaceWithoutAreaGetsTheZeroNormal) {
  const testing_support::TempDir temp;
  // A triangle, then one whose corners lie on a line, and one that repeats a corner.
  auto m = load_mesh_file(
      write_file(temp.path(), "degenerate.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\nf 1 1 3\n"));
  ASSERT_TRUE(m.ok()) << format(m.errors());
  EXPECT_EQ(m->normals[m->indices[0]], (std::array<float, 3>{0, 0, 1}));
  for (std::size_t corner = 3; corner < 9; ++corner)
    EXPECT_EQ(m->normals[m->indices[corner]], (std::array<float, 3>{0, 0, 0})) << corner;
  // In a smoothing group it adds nothing to its neighbours' normals.
  auto smooth = load_mesh_file(
      write_file(temp.path(), "degenerate_smooth.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\ns 1\nf 1 2 3\nf 1 2 4\n"));
  ASSERT_TRUE(smooth.ok()) << format(smooth.errors());
  for (std::size_t corner = 0; corner < 3; ++corner)
    EXPECT_EQ(smooth->normals[smooth->indices[corner]], (std::array<float, 3>{0, 0, 1})) << corner;
  EXPECT_EQ(smooth->normals[smooth->indices[5]], (std::array<float, 3>{0, 0, 0})) << "vertex 4: only the line";
}

TEST(Mesh, NormalsAFileGivesAreMarkedGiven) {
  auto cube = load_mesh_file(kData / "cube.obj");
  ASSERT_TRUE(cube.ok());
  EXPECT_EQ(cube->normal_source, NormalSource::Given);
  EXPECT_EQ(computed_normals_note(NormalSource::Given), "");
  EXPECT_EQ(uv_sphere().normal_source, NormalSource::Given);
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
