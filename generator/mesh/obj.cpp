// OBJ through tinyobjloader: its attribute arrays and per-corner index
// triples become one vertex per distinct (position, normal, uv) triple.
#include <tiny_obj_loader.h>

#include <fmt/format.h>

#include <map>
#include <optional>
#include <string>
#include <tuple>

#include "common/limits.h"
#include "mesh/mesh.h"

namespace phongc::mesh_detail {
namespace {

using Key = std::tuple<int, int, int>;  // position, normal, uv index (-1: none).

// Whether every corner of every face names a normal (and a uv).
std::pair<bool, bool> every_corner_has(const std::vector<tinyobj::shape_t>& shapes) {
  bool normals = true, uvs = true;
  for (const auto& shape : shapes) {
    for (const auto& index : shape.mesh.indices) {
      normals = normals && index.normal_index >= 0;
      uvs = uvs && index.texcoord_index >= 0;
    }
  }
  return {normals, uvs};
}

// A corner naming a position, normal or uv the file does not have
// (tinyobjloader passes such indices on unchecked).
std::optional<std::string> bad_corner(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes) {
  const auto outside = [](int index, std::size_t count) { return index >= 0 && std::size_t(index) >= count; };
  for (const auto& shape : shapes) {
    for (const auto& index : shape.mesh.indices) {
      if (index.vertex_index < 0 || outside(index.vertex_index, attrib.vertices.size() / 3))
        return fmt::format("names vertex {} of its {}", index.vertex_index + 1, attrib.vertices.size() / 3);
      if (outside(index.normal_index, attrib.normals.size() / 3))
        return fmt::format("names normal {} of its {}", index.normal_index + 1, attrib.normals.size() / 3);
      if (outside(index.texcoord_index, attrib.texcoords.size() / 2))
        return fmt::format("names texture coordinate {} of its {}", index.texcoord_index + 1,
                           attrib.texcoords.size() / 2);
    }
  }
  return std::nullopt;
}

}  // namespace

Result<Mesh> load_obj(const std::string& text, const std::string& file) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, "", config)) {
    const std::string error = reader.Error().empty() ? "tinyobjloader refused it" : reader.Error();
    return make<diag::MeshParseFailed>(error.substr(0, error.find_last_not_of("\n") + 1)).in(file);
  }
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  const auto& shapes = reader.GetShapes();
  std::size_t corners = 0;
  for (const auto& shape : shapes) corners += shape.mesh.indices.size();
  if (corners / 3 > kMaxMeshTriangles) {
    return make<diag::MeshUnusable>(fmt::format("has {} triangles", corners / 3),
                                    fmt::format("at most {}", kMaxMeshTriangles))
        .in(file);
  }
  if (auto bad = bad_corner(attrib, shapes))
    return make<diag::MeshUnusable>("has a face that " + *bad, "indices of what the file defines").in(file);
  const auto [has_normals, has_uvs] = every_corner_has(shapes);
  Mesh mesh;
  std::map<Key, std::uint32_t> vertices;
  std::vector<int> position_of;  // Each vertex's position index, for computed normals.
  for (const auto& shape : shapes) {
    for (const auto& index : shape.mesh.indices) {
      const Key key{index.vertex_index, has_normals ? index.normal_index : -1, has_uvs ? index.texcoord_index : -1};
      const auto [it, added] = vertices.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
      if (added) {
        const auto v = static_cast<std::size_t>(index.vertex_index) * 3;
        mesh.positions.push_back({attrib.vertices[v], attrib.vertices[v + 1], attrib.vertices[v + 2]});
        if (has_normals) {
          const auto n = static_cast<std::size_t>(index.normal_index) * 3;
          mesh.normals.push_back({attrib.normals[n], attrib.normals[n + 1], attrib.normals[n + 2]});
        }
        if (has_uvs) {
          const auto t = static_cast<std::size_t>(index.texcoord_index) * 2;
          mesh.uvs.push_back({attrib.texcoords[t], attrib.texcoords[t + 1]});
        }
        position_of.push_back(index.vertex_index);
      }
      mesh.indices.push_back(it->second);
    }
  }
  if (!has_normals && !mesh.positions.empty()) {
    // Smooth across vertices that share a position but not a uv: sum per
    // position index, then hand each vertex its position's normal.
    std::vector<std::uint32_t> position_indices;
    position_indices.reserve(mesh.indices.size());
    for (const std::uint32_t i : mesh.indices) position_indices.push_back(static_cast<std::uint32_t>(position_of[i]));
    std::vector<std::array<float, 3>> positions(attrib.vertices.size() / 3);
    for (std::size_t p = 0; p < positions.size(); ++p)
      positions[p] = {attrib.vertices[3 * p], attrib.vertices[3 * p + 1], attrib.vertices[3 * p + 2]};
    const auto by_position = computed_normals(positions, position_indices);
    for (const int p : position_of) mesh.normals.push_back(by_position[static_cast<std::size_t>(p)]);
  }
  return mesh;
}

}  // namespace phongc::mesh_detail
