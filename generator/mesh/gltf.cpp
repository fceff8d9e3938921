// glTF 2.0 through tinygltf: the triangle primitives of the default scene's
// nodes, each transformed by its node's matrix (or TRS), into one mesh.
#include <tiny_gltf.h>

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstring>

#include "common/limits.h"
#include "common/matrix.h"
#include "mesh/mesh.h"

namespace phongc::mesh_detail {
namespace {

using Matrix = Matrix4;  // Column-major, as glTF stores it.
constexpr Matrix kIdentity = kIdentity4;
// Node hierarchies deeper than this are refused (a valid file has no cycles;
// this stops one that does).
constexpr int kMaxNodeDepth = 64;

// The node's local matrix: `matrix`, or translation * rotation * scale.
Matrix local_matrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    Matrix m;
    std::copy(node.matrix.begin(), node.matrix.end(), m.begin());
    return m;
  }
  Matrix m = kIdentity;
  if (node.scale.size() == 3)
    for (int i = 0; i < 3; ++i) m[i * 5] = node.scale[i];
  if (node.rotation.size() == 4) {
    const double x = node.rotation[0], y = node.rotation[1], z = node.rotation[2], w = node.rotation[3];
    const Matrix r{1 - 2 * (y * y + z * z), 2 * (x * y + z * w),     2 * (x * z - y * w),     0,
                   2 * (x * y - z * w),     1 - 2 * (x * x + z * z), 2 * (y * z + x * w),     0,
                   2 * (x * z + y * w),     2 * (y * z - x * w),     1 - 2 * (x * x + y * y), 0,
                   0,                       0,                       0,                       1};
    m = multiply(r, m);
  }
  if (node.translation.size() == 3) {
    Matrix t = kIdentity;
    for (int i = 0; i < 3; ++i) t[12 + i] = node.translation[i];
    m = multiply(t, m);
  }
  return m;
}

// The inverse transpose of m's upper 3x3 (for normals), as columns; zero for a singular m.
std::array<std::array<double, 3>, 3> normal_matrix(const Matrix& m) {
  const auto a = [&m](int r, int c) { return m[c * 4 + r]; };
  std::array<std::array<double, 3>, 3> cof{};  // cof[c][r]: the cofactor of (r, c) = (inverse transpose) * det.
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
      cof[c][r] = a(r1, c1) * a(r2, c2) - a(r1, c2) * a(r2, c1);
    }
  // Normals are normalised by the shader, so the determinant's scale does not
  // matter; only its sign (a mirroring transform) does.
  const double det = a(0, 0) * cof[0][0] + a(0, 1) * cof[1][0] + a(0, 2) * cof[2][0];
  if (det < 0)
    for (auto& column : cof)
      for (auto& x : column) x = -x;
  return cof;
}

class GltfReader {
 public:
  GltfReader(const tinygltf::Model& model, std::string file) : model_(model), file_(std::move(file)) {}

  Result<Mesh> read() {
    std::vector<int> roots;
    if (!model_.scenes.empty()) {
      const auto scene = static_cast<std::size_t>(model_.defaultScene >= 0 ? model_.defaultScene : 0);
      if (scene >= model_.scenes.size()) return unusable("names a default scene it does not have", "a valid file");
      roots = model_.scenes[scene].nodes;
    } else {
      for (std::size_t i = 0; i < model_.nodes.size(); ++i) roots.push_back(static_cast<int>(i));
    }
    for (const int node : roots)
      if (auto error = visit(node, kIdentity, 0)) return *error;
    // With no nodes at all, every mesh as it is.
    if (roots.empty())
      for (std::size_t i = 0; i < model_.meshes.size(); ++i)
        if (auto error = add_mesh(static_cast<int>(i), kIdentity)) return *error;
    if (missing_uvs_) mesh_.uvs.clear();
    return std::move(mesh_);
  }

 private:
  Diagnostic unusable(std::string what, std::string allowed) const {
    return make<diag::MeshUnusable>(std::move(what), std::move(allowed)).in(file_);
  }

  std::optional<Diagnostic> visit(int index, const Matrix& parent, int depth) {
    if (index < 0 || static_cast<std::size_t>(index) >= model_.nodes.size())
      return unusable(fmt::format("names node {}, which it does not have", index), "a valid file");
    if (depth > kMaxNodeDepth)
      return unusable(fmt::format("nests nodes deeper than {}", kMaxNodeDepth), "a node hierarchy without cycles");
    const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(index)];
    const Matrix world = multiply(parent, local_matrix(node));
    if (node.mesh >= 0)
      if (auto error = add_mesh(node.mesh, world)) return error;
    for (const int child : node.children)
      if (auto error = visit(child, world, depth + 1)) return error;
    return std::nullopt;
  }

  std::optional<Diagnostic> add_mesh(int index, const Matrix& world) {
    if (static_cast<std::size_t>(index) >= model_.meshes.size())
      return unusable(fmt::format("names mesh {}, which it does not have", index), "a valid file");
    for (const auto& primitive : model_.meshes[static_cast<std::size_t>(index)].primitives)
      if (auto error = add_primitive(primitive, world)) return error;
    return std::nullopt;
  }

  // The elements of accessor `index` as doubles, `components` each (a float
  // accessor, or for uvs a normalised unsigned byte or short one).
  Result<std::vector<double>> read_accessor(int index, int type, int components, const char* what) const {
    if (index < 0 || static_cast<std::size_t>(index) >= model_.accessors.size())
      return unusable(fmt::format("has no accessor {} for {}", index, what), "a valid file");
    const tinygltf::Accessor& accessor = model_.accessors[static_cast<std::size_t>(index)];
    const bool normalized = accessor.normalized && (accessor.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                                    accessor.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    if (accessor.type != type || (accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !normalized))
      return unusable(fmt::format("stores {} in a layout phongc does not read", what),
                      fmt::format("{} as {} floats", what, components));
    if (accessor.sparse.isSparse) return unusable(fmt::format("stores {} sparsely", what), "dense accessors");
    return elements(accessor, components, what);
  }

  Result<std::vector<double>> elements(const tinygltf::Accessor& accessor, int components, const char* what) const {
    if (accessor.bufferView < 0 || static_cast<std::size_t>(accessor.bufferView) >= model_.bufferViews.size())
      return unusable(fmt::format("has {} without a buffer view", what), "a valid file");
    const tinygltf::BufferView& view = model_.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model_.buffers.size())
      return unusable(fmt::format("has {} in a missing buffer", what), "a valid file");
    const std::vector<unsigned char>& data = model_.buffers[static_cast<std::size_t>(view.buffer)].data;
    const int size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType));
    const int stride = accessor.ByteStride(view);
    const std::size_t element = static_cast<std::size_t>(size) * static_cast<std::size_t>(components);
    const std::size_t start = view.byteOffset + accessor.byteOffset;
    if (stride <= 0 || accessor.count > kMaxMeshVertices * 3 ||
        (accessor.count > 0 &&
         (start + (accessor.count - 1) * static_cast<std::size_t>(stride) + element > view.byteOffset + view.byteLength ||
          view.byteOffset + view.byteLength > data.size())))
      return unusable(fmt::format("has {} past the end of its buffer", what), "accessors inside their buffers");
    std::vector<double> out;
    out.reserve(accessor.count * static_cast<std::size_t>(components));
    for (std::size_t i = 0; i < accessor.count; ++i) {
      const unsigned char* at = data.data() + start + i * static_cast<std::size_t>(stride);
      for (int c = 0; c < components; ++c) out.push_back(component(at + c * size, accessor.componentType));
    }
    return out;
  }

  static double component(const unsigned char* at, int type) {
    if (type == TINYGLTF_COMPONENT_TYPE_FLOAT) {
      float f;
      std::memcpy(&f, at, sizeof f);
      return f;
    }
    if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) return *at / 255.0;
    std::uint16_t u;
    std::memcpy(&u, at, sizeof u);
    return u / 65535.0;
  }

  // The primitive's indices (0, 1, 2, ... without an accessor), offset by `base`.
  Result<std::vector<std::uint32_t>> read_indices(const tinygltf::Primitive& primitive, std::size_t count,
                                                  std::uint32_t base) const {
    std::vector<std::uint32_t> out;
    if (primitive.indices < 0) {
      for (std::size_t i = 0; i < count; ++i) out.push_back(base + static_cast<std::uint32_t>(i));
      return out;
    }
    if (static_cast<std::size_t>(primitive.indices) >= model_.accessors.size())
      return unusable("has no accessor for its indices", "a valid file");
    const tinygltf::Accessor& accessor = model_.accessors[static_cast<std::size_t>(primitive.indices)];
    const int type = accessor.componentType;
    if (accessor.type != TINYGLTF_TYPE_SCALAR || accessor.sparse.isSparse ||
        (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
         type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
      return unusable("stores indices in a layout phongc does not read", "unsigned byte, short or int scalars");
    auto raw = raw_indices(accessor);
    if (!raw) return raw.errors();
    for (const std::uint32_t i : *raw) {
      if (i >= count) return unusable(fmt::format("has the index {} but {} vertices", i, count), "indices below it");
      out.push_back(base + i);
    }
    return out;
  }

  Result<std::vector<std::uint32_t>> raw_indices(const tinygltf::Accessor& accessor) const {
    // Read through elements() as normalised values would lose nothing for
    // bytes and shorts, but not for ints: read the words directly.
    if (accessor.bufferView < 0 || static_cast<std::size_t>(accessor.bufferView) >= model_.bufferViews.size())
      return unusable("has indices without a buffer view", "a valid file");
    const tinygltf::BufferView& view = model_.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model_.buffers.size())
      return unusable("has indices in a missing buffer", "a valid file");
    const std::vector<unsigned char>& data = model_.buffers[static_cast<std::size_t>(view.buffer)].data;
    const int size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType));
    const int stride = accessor.ByteStride(view);
    const std::size_t start = view.byteOffset + accessor.byteOffset;
    if (stride <= 0 || accessor.count > kMaxMeshTriangles * 3 ||
        (accessor.count > 0 &&
         (start + (accessor.count - 1) * static_cast<std::size_t>(stride) + static_cast<std::size_t>(size) >
              view.byteOffset + view.byteLength ||
          view.byteOffset + view.byteLength > data.size())))
      return unusable("has indices past the end of their buffer", "accessors inside their buffers");
    std::vector<std::uint32_t> out;
    out.reserve(accessor.count);
    for (std::size_t i = 0; i < accessor.count; ++i) {
      const unsigned char* at = data.data() + start + i * static_cast<std::size_t>(stride);
      std::uint32_t value = 0;
      if (size == 1) value = *at;
      if (size == 2) {
        std::uint16_t u;
        std::memcpy(&u, at, sizeof u);
        value = u;
      }
      if (size == 4) std::memcpy(&value, at, sizeof value);
      out.push_back(value);
    }
    return out;
  }

  std::optional<Diagnostic> add_primitive(const tinygltf::Primitive& primitive, const Matrix& world) {
    if (primitive.mode != TINYGLTF_MODE_TRIANGLES && primitive.mode != -1)
      return unusable(fmt::format("has a primitive of mode {}", primitive.mode), "triangles (mode 4)");
    const auto attribute = [&primitive](const char* name) {
      const auto it = primitive.attributes.find(name);
      return it == primitive.attributes.end() ? -1 : it->second;
    };
    if (attribute("POSITION") < 0) return unusable("has a primitive without POSITION", "every primitive with one");
    auto positions = read_accessor(attribute("POSITION"), TINYGLTF_TYPE_VEC3, 3, "POSITION");
    if (!positions) return positions.errors().front();
    const std::size_t count = positions->size() / 3;
    if (mesh_.positions.size() + count > kMaxMeshVertices)
      return unusable(fmt::format("has more than {} vertices", kMaxMeshVertices), fmt::format("at most {}", kMaxMeshVertices));
    const auto base = static_cast<std::uint32_t>(mesh_.positions.size());
    auto indices = read_indices(primitive, count, base);
    if (!indices) return indices.errors().front();
    for (std::size_t i = 0; i < count; ++i) mesh_.positions.push_back(transformed(world, &(*positions)[3 * i], 1));
    if (auto error = add_normals(attribute("NORMAL"), world, count, base, *indices)) return error;
    if (auto error = add_uvs(attribute("TEXCOORD_0"), count)) return error;
    mesh_.indices.insert(mesh_.indices.end(), indices->begin(), indices->end());
    return std::nullopt;
  }

  std::optional<Diagnostic> add_normals(int accessor, const Matrix& world, std::size_t count, std::uint32_t base,
                                        const std::vector<std::uint32_t>& indices) {
    if (accessor < 0) {
      // Computed from this primitive's own triangles, in world space.
      std::vector<std::array<float, 3>> positions(mesh_.positions.begin() + base, mesh_.positions.end());
      std::vector<std::uint32_t> local;
      local.reserve(indices.size());
      for (const std::uint32_t i : indices) local.push_back(i - base);
      const auto normals = computed_normals(positions, local);
      mesh_.normals.insert(mesh_.normals.end(), normals.begin(), normals.end());
      return std::nullopt;
    }
    auto normals = read_accessor(accessor, TINYGLTF_TYPE_VEC3, 3, "NORMAL");
    if (!normals) return normals.errors().front();
    if (normals->size() != count * 3) return unusable("has a NORMAL count unlike its POSITION count", "one normal per vertex");
    const auto n = normal_matrix(world);
    for (std::size_t i = 0; i < count; ++i) {
      const double* v = &(*normals)[3 * i];
      mesh_.normals.push_back({static_cast<float>(n[0][0] * v[0] + n[1][0] * v[1] + n[2][0] * v[2]),
                               static_cast<float>(n[0][1] * v[0] + n[1][1] * v[1] + n[2][1] * v[2]),
                               static_cast<float>(n[0][2] * v[0] + n[1][2] * v[1] + n[2][2] * v[2])});
    }
    return std::nullopt;
  }

  std::optional<Diagnostic> add_uvs(int accessor, std::size_t count) {
    if (accessor < 0) {
      missing_uvs_ = true;
      return std::nullopt;
    }
    auto uvs = read_accessor(accessor, TINYGLTF_TYPE_VEC2, 2, "TEXCOORD_0");
    if (!uvs) return uvs.errors().front();
    if (uvs->size() != count * 2) return unusable("has a TEXCOORD_0 count unlike its POSITION count", "one uv per vertex");
    for (std::size_t i = 0; i < count; ++i)
      mesh_.uvs.push_back({static_cast<float>((*uvs)[2 * i]), static_cast<float>((*uvs)[2 * i + 1])});
    return std::nullopt;
  }

  static std::array<float, 3> transformed(const Matrix& m, const double* v, double w) {
    std::array<float, 3> out{};
    for (int r = 0; r < 3; ++r) out[r] = static_cast<float>(m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r] * w);
    return out;
  }

  const tinygltf::Model& model_;
  std::string file_;
  Mesh mesh_;
  bool missing_uvs_ = false;  // Some primitive has none: the mesh has none.
};

// Images are not needed: accept each without decoding it.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

}  // namespace

Result<Mesh> load_gltf(const std::string& bytes, bool binary, const std::filesystem::path& path) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  tinygltf::Model model;
  std::string error, warning;
  const std::string base = path.parent_path().string();
  const bool ok =
      binary ? loader.LoadBinaryFromMemory(&model, &error, &warning, reinterpret_cast<const unsigned char*>(bytes.data()),
                                           static_cast<unsigned int>(bytes.size()), base)
             : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(),
                                          static_cast<unsigned int>(bytes.size()), base);
  if (!ok) {
    if (error.empty()) error = "tinygltf refused it";
    return make<diag::MeshParseFailed>(error.substr(0, error.find_last_not_of("\n") + 1)).in(path.string());
  }
  return GltfReader(model, path.string()).read();
}

}  // namespace phongc::mesh_detail
