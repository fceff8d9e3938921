#pragma once
// Stage beside load: the surfaces `phongc render` draws. A mesh is what the
// vertex shader's attributes take (common/shader_interface.h): positions and
// normals, uvs where it has them, and triangles. Procedural meshes are made
// here; files are read by tinyobjloader (.obj) and tinygltf (.gltf, .glb),
// never by a parser of our own.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostic.h"

namespace phongc {

// Where a mesh's normals come from.
enum class NormalSource {
  Given,  // The file's, or the procedural mesh's own.
  // An OBJ without normals: each face's corners get its geometric normal
  // (flat shading, as an OBJ without smoothing groups means); a face without
  // area gets the zero normal, which the shader lights with ambient only
  // (docs/scene-format.md).
  FaceNormals,
  // The same, but the faces in a smoothing group (an 's 1' line, say) share
  // at each position the area-weighted sum of the group's face normals there.
  SmoothingGroups,
  // A glTF primitive without NORMAL: at each vertex the area-weighted sum of
  // its triangles' normals.
  VertexNormals,
};
// The note `render` prints for normals phongc made ("face normals used
// (flat shading)"); empty for Given.
std::string_view computed_normals_note(NormalSource source);

struct Mesh {
  std::string name;                             // "sphere", "floor", or the file's path.
  std::vector<std::array<float, 3>> positions;  // Object space.
  std::vector<std::array<float, 3>> normals;    // One per position; any length (the shader normalises).
  std::vector<std::array<float, 2>> uvs;        // One per position, or none.
  std::vector<std::uint32_t> indices;           // Triangles, three indices each.
  NormalSource normal_source = NormalSource::Given;

  std::size_t triangles() const { return indices.size() / 3; }
};

// A unit UV sphere at the origin: `stacks` rings from the +y pole (v = 0) to
// the -y pole (v = 1), `slices` segments around y (u = longitude / 2 pi, from
// +x towards -z, with a seam of duplicated vertices at u = 0 and 1). Each
// normal is its position. No degenerate triangles at the poles.
Mesh uv_sphere(int stacks = 48, int slices = 96);

// A floor under the unit sphere, for a grazing view from the examples'
// cameras: the square y = -1, x and z in [-2, 2], normal +y, u = (x + 2) / 4,
// v = (z + 2) / 4, two triangles.
Mesh floor_quad();

// `path` by its extension (case-insensitive): .obj (tinyobjloader,
// triangulated; materials ignored) or .gltf / .glb (tinygltf: every triangle
// primitive of the default scene's nodes, with their transforms; POSITION,
// NORMAL, TEXCOORD_0; images are not decoded). Normals a file lacks are
// computed, as NormalSource says and records. UVs are kept only when every
// vertex has them. Every limit is
// limits.h's (docs/checking.md). Refusals are input diagnostics naming the
// file: CannotReadInput, InputTooLarge (kMaxMeshFileBytes), MeshParseFailed
// (the loader's message), GltfReferenceRefused (a buffer or image outside
// the glTF's folder), MeshOverLimit, MeshUnusable (no triangles, an index
// out of range, an accessor outside its buffer, a non-finite coordinate, an
// unsupported layout), UnknownMeshFormat.
Result<Mesh> load_mesh_file(const std::filesystem::path& path);

// The same from the file's bytes, already read: `path` picks the reader by
// its extension and names the file in diagnostics, and a glTF's relative
// URIs are read from its folder (nothing else is opened; the file itself
// need not exist). For the fuzz targets and callers that hold the bytes.
Result<Mesh> load_mesh_bytes(const std::string& bytes, const std::filesystem::path& path);

// The mesh's bounding sphere: the centre of its axis-aligned box and the
// largest distance of a vertex from it (in double).
struct BoundingSphere {
  std::array<double, 3> centre{0, 0, 0};
  double radius = 0;
};
BoundingSphere bounding_sphere(const Mesh& mesh);

namespace mesh_detail {
// (b - a) x (c - a) in double: the face's normal, twice its area long.
std::array<double, 3> face_cross(const std::array<float, 3>& a, const std::array<float, 3>& b,
                                 const std::array<float, 3>& c);
// `sum` at unit length, in float, so that the shader's inputs are ordinary
// whatever the mesh's scale; the zero vector for a zero (or too small) sum.
std::array<float, 3> unit_normal(const std::array<double, 3>& sum);
// Area-weighted vertex normals from the triangles (used by the loaders).
std::vector<std::array<float, 3>> computed_normals(const std::vector<std::array<float, 3>>& positions,
                                                   const std::vector<std::uint32_t>& indices);
// The checks every loaded mesh passes (limits, indices, finiteness); the
// diagnostics name `file`.
std::optional<Diagnostic> check_mesh(const Mesh& mesh, const std::string& file);
// MeshOverLimit: the mesh has `what`, at most `limit` allowed.
Diagnostic over_limit(const std::string& what, const std::string& limit, const std::string& file);
Result<Mesh> load_obj(const std::string& text, const std::string& file);
Result<Mesh> load_gltf(const std::string& bytes, bool binary, const std::filesystem::path& path);
}  // namespace mesh_detail

}  // namespace phongc
