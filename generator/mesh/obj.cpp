// OBJ through tinyobjloader: its attribute arrays and per-corner index
// triples become one vertex per distinct (position, normal, uv) triple.
#include <tiny_obj_loader.h>

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>

#include "common/limits.h"
#include "common/printable.h"
#include "mesh/mesh.h"

namespace phongc::mesh_detail {
namespace {

// A vertex: its position, normal and uv indices (-1: none), and the bits of
// its computed normal (0 with the file's).
using Key = std::tuple<int, int, int, std::uint32_t, std::uint32_t, std::uint32_t>;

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

// What an OBJ's lines ask tinyobjloader to store, counted in its text
// before it is parsed, so that a file over a limit is refused before its
// arrays are built or its polygons triangulated. Lines end at "\n", "\r\n"
// or a lone "\r" and leading blanks are skipped, as tinyobjloader reads
// them; each blank-separated word after "f", "l" or "p" is at most one
// corner to it, so these counts bound what it stores. Every kind of line it
// keeps something for is counted: vertex data, elements (a face, line or
// point list costs a few dozen bytes even when empty), the lines that
// start a shape or name a material (each may add a shape or a warning) and
// the names on g and mtllib lines (each a string of its own, however short).
// Tag lines ("t") are refused: phongc has no use for them, and each asks
// tinyobjloader for thousands of values that it then copies into every shape.
// The rest keep no more than a few bytes for each byte of their line (the
// weights of a vw line, the name of an o or usemtl line), nothing ("#", "s")
// or are ignored.
class ObjCensus {
 public:
  explicit ObjCensus(const std::string& file) : file_(file) {}

  std::optional<Diagnostic> scan(std::string_view text) {
    std::size_t start = 0;
    int line = 1;
    while (start < text.size()) {
      const std::size_t end = std::min(text.find_first_of("\r\n", start), text.size());
      if (auto error = count_line(text.substr(start, end - start), line)) return error;
      start = end + (text.compare(end, 2, "\r\n") == 0 ? 2 : 1);
      ++line;
    }
    return totals_error();
  }

 private:
  std::optional<Diagnostic> count_line(std::string_view line, int number) {
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos) return std::nullopt;
    const std::string_view rest = line.substr(first);
    const auto keyword = [&rest](std::string_view word) {
      return rest.size() > word.size() && rest.starts_with(word) &&
             (rest[word.size()] == ' ' || rest[word.size()] == '\t');
    };
    if (keyword("t"))
      return make<diag::MeshUnusable>("has a tag line ('t')", "no 't' lines (phongc does not read tags)")
          .in(file_)
          .at({number, static_cast<int>(first + 1)});
    positions_ += keyword("v");
    normals_ += keyword("vn");
    uvs_ += keyword("vt");
    weights_ += keyword("vw");
    // tinyobjloader takes these two as prefixes, blank or not.
    groups_ += keyword("g") || keyword("o") || rest.starts_with("usemtl") || rest.starts_with("mtllib");
    if (keyword("g") || keyword("mtllib")) names_ += words(rest) - 1;
    if (!keyword("f") && !keyword("l") && !keyword("p")) return std::nullopt;
    ++elements_;
    const std::size_t corners = words(rest.substr(2));
    corners_ += corners;
    if (rest[0] != 'f') return std::nullopt;
    if (corners > kMaxObjFaceCorners)
      return over_limit(fmt::format("a face of {} corners", corners),
                        fmt::format("{} corners in one face", kMaxObjFaceCorners), file_)
          .at({number, static_cast<int>(first + 1)});
    if (corners >= 3) triangles_ += corners - 2;
    return std::nullopt;
  }

  static std::size_t words(std::string_view text) {
    std::size_t count = 0;
    bool in_word = false;
    for (const char c : text) {
      const bool blank = c == ' ' || c == '\t';
      count += !blank && !in_word;
      in_word = !blank;
    }
    return count;
  }

  std::optional<Diagnostic> totals_error() const {
    const auto check = [this](std::size_t count, std::size_t limit, const char* what) -> std::optional<Diagnostic> {
      if (count <= limit) return std::nullopt;
      return over_limit(fmt::format("{} {}", count, what), fmt::format("{} {}", limit, what), file_);
    };
    if (auto e = check(positions_, kMaxMeshVertices, "positions (v lines)")) return e;
    if (auto e = check(normals_, kMaxMeshVertices, "normals (vn lines)")) return e;
    if (auto e = check(uvs_, kMaxMeshVertices, "texture coordinates (vt lines)")) return e;
    if (auto e = check(weights_, kMaxMeshVertices, "vertex weights (vw lines)")) return e;
    if (auto e = check(groups_, kMaxObjGroups, "g, o, usemtl and mtllib lines")) return e;
    if (auto e = check(names_, kMaxObjGroupNames, "names on g and mtllib lines")) return e;
    if (auto e = check(elements_, kMaxMeshTriangles, "faces, lines and point lists (f, l, p lines)")) return e;
    if (auto e = check(triangles_, kMaxMeshTriangles, "triangles")) return e;
    return check(corners_, kMaxMeshCorners, "corners of faces, lines and points");
  }

  const std::string& file_;
  std::size_t positions_ = 0, normals_ = 0, uvs_ = 0, weights_ = 0, groups_ = 0, names_ = 0;
  std::size_t elements_ = 0, corners_ = 0, triangles_ = 0;
};

// Normals for an OBJ without them, triangle by triangle in the order of the
// shapes' indices: a triangle outside any smoothing group (tinyobjloader's
// id 0: no 's' line, or 's off') gets its own face normal; one inside group
// g gets, at each corner, the sum of the group's face normals at that
// position (area weighted, across uv seams), at unit length.
class FaceNormals {
 public:
  FaceNormals(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes, bool needed) {
    if (!needed) return;
    for (const auto& shape : shapes) {
      const auto& indices = shape.mesh.indices;
      // One id per triangle after triangulation; anything else is read as no groups.
      const auto& ids = shape.mesh.smoothing_group_ids;
      const bool grouped = ids.size() * 3 == indices.size();
      for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const auto at = [&](std::size_t k) {
          const auto v = static_cast<std::size_t>(indices[t + k].vertex_index) * 3;
          return std::array<float, 3>{attrib.vertices[v], attrib.vertices[v + 1], attrib.vertices[v + 2]};
        };
        const std::array<double, 3> cross = face_cross(at(0), at(1), at(2));
        const unsigned group = grouped ? ids[t / 3] : 0;
        groups_.push_back(group);
        faces_.push_back(unit_normal(cross));
        if (group == 0) continue;
        for (std::size_t k = 0; k < 3; ++k) {
          auto& sum = sums_[{indices[t + k].vertex_index, group}];
          for (int c = 0; c < 3; ++c) sum[c] += cross[c];
        }
      }
    }
    for (const auto& [corner, sum] : sums_) smooth_[corner] = unit_normal(sum);
  }

  bool smoothed() const { return !smooth_.empty(); }

  // The normal of `triangle`'s corner at `position`.
  std::array<float, 3> normal(std::size_t triangle, int position) const {
    if (triangle >= groups_.size()) return {0, 0, 0};  // Not a whole triangle: check_mesh refuses the mesh.
    if (groups_[triangle] == 0) return faces_[triangle];
    const auto it = smooth_.find({position, groups_[triangle]});
    return it == smooth_.end() ? std::array<float, 3>{0, 0, 0} : it->second;
  }

 private:
  std::vector<unsigned> groups_;
  std::vector<std::array<float, 3>> faces_;
  std::map<std::pair<int, unsigned>, std::array<double, 3>> sums_;
  std::map<std::pair<int, unsigned>, std::array<float, 3>> smooth_;
};

}  // namespace

Result<Mesh> load_obj(const std::string& text, const std::string& file) {
  if (auto error = ObjCensus(file).scan(text)) return *error;
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, "", config)) {
    const std::string error = reader.Error().empty() ? "tinyobjloader refused it" : reader.Error();
    return make<diag::MeshParseFailed>(printable(error.substr(0, error.find_last_not_of("\n") + 1))).in(file);
  }
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  const auto& shapes = reader.GetShapes();
  if (auto bad = bad_corner(attrib, shapes))
    return make<diag::MeshUnusable>("has a face that " + *bad, "indices of what the file defines").in(file);
  const auto [has_normals, has_uvs] = every_corner_has(shapes);
  const FaceNormals faces(attrib, shapes, !has_normals);
  Mesh mesh;
  if (!has_normals) mesh.normal_source = faces.smoothed() ? NormalSource::SmoothingGroups : NormalSource::FaceNormals;
  std::map<Key, std::uint32_t> vertices;
  std::size_t triangle = 0;
  for (const auto& shape : shapes) {
    for (std::size_t corner = 0; corner < shape.mesh.indices.size(); ++corner) {
      const tinyobj::index_t& index = shape.mesh.indices[corner];
      // A computed normal is part of the vertex: corners of faces that meet
      // at an angle are distinct vertices.
      const std::array<float, 3> computed =
          has_normals ? std::array<float, 3>{} : faces.normal(triangle, index.vertex_index);
      // (+ 0.0f: -0 and +0 are one normal.)
      const auto bits = [&computed](int c) { return std::bit_cast<std::uint32_t>(computed[c] + 0.0f); };
      const Key key{index.vertex_index,
                    has_normals ? index.normal_index : -1,
                    has_uvs ? index.texcoord_index : -1,
                    bits(0),
                    bits(1),
                    bits(2)};
      if (corner % 3 == 2) ++triangle;
      const auto [it, added] = vertices.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
      if (added) {
        // Distinct (position, normal, uv) triples may outnumber the
        // positions: stop at the limit rather than build them all.
        if (mesh.positions.size() == kMaxMeshVertices)
          return over_limit(fmt::format("more than {} vertices{}", kMaxMeshVertices,
                                        has_normals ? "" : " (each face's corners its own, with face normals)"),
                            fmt::format("{} vertices", kMaxMeshVertices), file);
        const auto v = static_cast<std::size_t>(index.vertex_index) * 3;
        mesh.positions.push_back({attrib.vertices[v], attrib.vertices[v + 1], attrib.vertices[v + 2]});
        if (has_normals) {
          const auto n = static_cast<std::size_t>(index.normal_index) * 3;
          mesh.normals.push_back({attrib.normals[n], attrib.normals[n + 1], attrib.normals[n + 2]});
        } else {
          mesh.normals.push_back(computed);
        }
        if (has_uvs) {
          const auto t = static_cast<std::size_t>(index.texcoord_index) * 2;
          mesh.uvs.push_back({attrib.texcoords[t], attrib.texcoords[t + 1]});
        }
      }
      mesh.indices.push_back(it->second);
    }
  }
  return mesh;
}

}  // namespace phongc::mesh_detail
