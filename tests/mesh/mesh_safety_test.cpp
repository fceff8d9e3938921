// Hostile mesh files: glTF references outside the glTF's folder, offsets
// chosen to wrap, accessors outside their views and views outside their
// buffers, a .glb whose chunks overrun it, and OBJ and glTF files over the
// limits of docs/checking.md. Each is refused as an input error naming the
// file, before anything outside the folder is read.
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/limits.h"
#include "mesh/mesh.h"
#include "support/temp_dir.h"

namespace phongc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t group = 0;
    for (std::size_t k = 0; k < 3; ++k) group = group << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? digits[(group >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

// One triangle's buffer: three float positions (bytes 0..35), then three
// unsigned-short indices 0, 1, 2 (36..41) and two bytes of padding.
std::string triangle_bytes() {
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::uint16_t indices[4] = {0, 1, 2, 0};
  std::string bytes(sizeof positions + sizeof indices, '\0');
  std::memcpy(bytes.data(), positions, sizeof positions);
  std::memcpy(bytes.data() + sizeof positions, indices, sizeof indices);
  return bytes;
}

// A glTF of that triangle, its buffer at `uri` (a data: URI by default).
json triangle_gltf(const std::string& uri = "data:application/octet-stream;base64," + base64(triangle_bytes())) {
  return {
      {"asset", {{"version", "2.0"}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}, {"mode", 4}}}}}}},
      {"buffers", {{{"uri", uri}, {"byteLength", 44}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
        {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 6}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
        {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}}},
  };
}

fs::path write(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

void expect_refused(const Result<Mesh>& mesh, std::uint16_t id, const fs::path& file, const std::string& words) {
  ASSERT_FALSE(mesh.ok()) << file;
  const Diagnostic& d = mesh.errors()[0];
  EXPECT_EQ(d.id, id) << format(mesh.errors());
  EXPECT_EQ(exit_status(mesh.errors()), 2);
  EXPECT_EQ(d.file, file.string());
  EXPECT_NE(format(mesh.errors()).find(words), std::string::npos) << format(mesh.errors());
}

class GltfFolder : public ::testing::Test {
 protected:
  // temp/scene/ holds the glTF; temp/ itself is outside it.
  fs::path scene_dir() const { return temp_.path() / "scene"; }
  fs::path gltf(const json& document, const std::string& name = "mesh.gltf") const {
    return write(scene_dir() / name, document.dump());
  }
  Result<Mesh> load(const json& document) const { return load_mesh_file(gltf(document)); }

  testing_support::TempDir temp_;
};

TEST_F(GltfFolder, ABufferInsideTheFolderIsRead) {
  write(scene_dir() / "data" / "triangle.bin", triangle_bytes());
  auto mesh = load(triangle_gltf("data/triangle.bin"));
  ASSERT_TRUE(mesh.ok()) << format(mesh.errors());
  EXPECT_EQ(mesh->triangles(), 1u);
  // Percent-encoded as a URI may be, and through a link that stays inside.
  fs::create_symlink("data/triangle.bin", scene_dir() / "alias.bin");
  EXPECT_TRUE(load(triangle_gltf("dat%61/triangle.bin")).ok());
  EXPECT_TRUE(load(triangle_gltf("alias.bin")).ok());
}

TEST_F(GltfFolder, AnAbsolutePathIsRefusedAndLocated) {
  const fs::path path = gltf(triangle_gltf("/etc/passwd"));
  auto mesh = load_mesh_file(path);
  expect_refused(mesh, diag::GltfReferenceRefused::def.id, path, "'/etc/passwd', an absolute path");
  EXPECT_GT(mesh.errors()[0].location.line, 0);
  EXPECT_EQ(mesh.errors()[0].pointer, "/buffers/0/uri");
}

TEST_F(GltfFolder, ClimbingOutIsRefusedEvenWhereTheFileExists) {
  write(temp_.path() / "x.bin", triangle_bytes());
  for (const std::string uri : {"../x.bin", "data/../../x.bin", "%2e%2e/x.bin", "./../x.bin"}) {
    const fs::path path = gltf(triangle_gltf(uri));
    expect_refused(load_mesh_file(path), diag::GltfReferenceRefused::def.id, path, "climbs with '..'");
  }
}

TEST_F(GltfFolder, ALinkOutOfTheFolderIsRefused) {
  const fs::path outside = write(temp_.path() / "secret.bin", triangle_bytes());
  fs::create_directories(scene_dir() / "sub");
  fs::create_symlink(outside, scene_dir() / "link.bin");
  fs::create_directory_symlink(temp_.path(), scene_dir() / "sub" / "up");
  for (const std::string uri : {"link.bin", "sub/up/secret.bin"}) {
    const fs::path path = gltf(triangle_gltf(uri));
    expect_refused(load_mesh_file(path), diag::GltfReferenceRefused::def.id, path, "outside the glTF's folder");
  }
}

TEST_F(GltfFolder, ASiblingFolderSharingThePrefixIsOutside) {
  write(temp_.path() / "scene-other" / "x.bin", triangle_bytes());
  fs::create_directories(scene_dir());
  fs::create_symlink(temp_.path() / "scene-other" / "x.bin", scene_dir() / "x.bin");
  const fs::path path = gltf(triangle_gltf("x.bin"));
  expect_refused(load_mesh_file(path), diag::GltfReferenceRefused::def.id, path, "outside the glTF's folder");
  // The folder itself is no file.
  expect_refused(load(triangle_gltf(".")), diag::MeshParseFailed::def.id, path, "not a regular file");
}

TEST_F(GltfFolder, ImagesAreConfinedLikeBuffers) {
  json document = triangle_gltf();
  document["images"] = {{{"uri", "/etc/hostname"}}};
  const fs::path path = gltf(document);
  expect_refused(load_mesh_file(path), diag::GltfReferenceRefused::def.id, path, "an absolute path");
}

TEST_F(GltfFolder, TheWorkingDirectoryIsNeverSearched) {
  // tinygltf's own search falls back to ".": a name missing from the folder
  // but present in the working directory must still be missing.
  const fs::path cwd = temp_.path() / "cwd";
  write(cwd / "only_here.bin", triangle_bytes());
  const fs::path path = gltf(triangle_gltf("only_here.bin"));
  const fs::path previous = fs::current_path();
  fs::current_path(cwd);
  auto mesh = load_mesh_file(path);
  fs::current_path(previous);
  expect_refused(mesh, diag::MeshParseFailed::def.id, path, "not found");
}

TEST_F(GltfFolder, AFifoIsRefusedWithoutBlocking) {
  fs::create_directories(scene_dir());
  ASSERT_EQ(::mkfifo((scene_dir() / "pipe.bin").c_str(), 0600), 0);
  const fs::path path = gltf(triangle_gltf("pipe.bin"));
  expect_refused(load_mesh_file(path), diag::MeshParseFailed::def.id, path, "not a regular file");
}

TEST_F(GltfFolder, AGlbIsConfinedToo) {
  // A .glb with no BIN chunk whose buffer names a file outside.
  std::string text = triangle_gltf("../x.bin").dump();
  text.resize((text.size() + 3) / 4 * 4, ' ');
  const auto word = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  const std::string glb = "glTF" + word(2) + word(static_cast<std::uint32_t>(20 + text.size())) +
                          word(static_cast<std::uint32_t>(text.size())) + "JSON" + text;
  const fs::path path = write(scene_dir() / "mesh.glb", glb);
  expect_refused(load_mesh_file(path), diag::GltfReferenceRefused::def.id, path, "climbs with '..'");
}

// A .glb of the triangle, its buffer in the BIN chunk; `bin_length` is
// what the chunk's header claims.
std::string triangle_glb(std::uint32_t bin_length) {
  json document = triangle_gltf();
  document["buffers"][0].erase("uri");
  std::string text = document.dump();
  text.resize((text.size() + 3) / 4 * 4, ' ');
  const std::string bin = triangle_bytes();
  const auto word = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  const auto length = static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size());
  return "glTF" + word(2) + word(length) + word(static_cast<std::uint32_t>(text.size())) + "JSON" + text +
         word(bin_length) + "BIN" + std::string(1, '\0') + bin;
}

TEST(Glb, TheBinChunkIsReadWithinTheFile) {
  const testing_support::TempDir temp;
  const fs::path good = write(temp.path() / "good.glb", triangle_glb(44));
  auto mesh = load_mesh_file(good);
  ASSERT_TRUE(mesh.ok()) << format(mesh.errors());
  EXPECT_EQ(mesh->positions[1], (std::array<float, 3>{1, 0, 0}));
  // tinygltf alone checks the chunk's data against the length without its
  // 8-byte header, and would read past the end.
  const fs::path overrun = write(temp.path() / "overrun.glb", triangle_glb(52));
  expect_refused(load_mesh_file(overrun), diag::MeshParseFailed::def.id, overrun, "BIN chunk ends past");
}

class GltfBounds : public ::testing::Test {
 protected:
  // Refused with `id`; where `pointer` is given, placed at that value.
  void expect_unusable(const json& document, const std::string& words, std::uint16_t id = diag::MeshUnusable::def.id,
                       const std::string& pointer = "") {
    const fs::path path = write(temp_.path() / "mesh.gltf", document.dump(1));
    auto mesh = load_mesh_file(path);
    expect_refused(mesh, id, path, words);
    if (pointer.empty() || mesh.ok()) return;
    EXPECT_EQ(mesh.errors()[0].pointer, pointer) << format(mesh.errors());
    EXPECT_GT(mesh.errors()[0].location.line, 1) << format(mesh.errors());
  }
  void expect_unusable(const json& document, const std::string& words, const std::string& pointer) {
    expect_unusable(document, words, diag::MeshUnusable::def.id, pointer);
  }
  testing_support::TempDir temp_;
};

TEST_F(GltfBounds, TheTriangleLoads) {
  const fs::path path = write(temp_.path() / "mesh.gltf", triangle_gltf().dump());
  auto mesh = load_mesh_file(path);
  ASSERT_TRUE(mesh.ok()) << format(mesh.errors());
  EXPECT_EQ(mesh->indices, (std::vector<std::uint32_t>{0, 1, 2}));
}

// start + (count - 1) * stride + size wraps past 2^64 to a small number:
// with 2^64 - 8, three 12-byte positions end at 2^64 + 28, which wraps to 28.
constexpr std::uint64_t kWrappingOffset = ~std::uint64_t{0} - 7;

TEST_F(GltfBounds, AWrappingOffsetIsRefusedInVertexAccessors) {
  json document = triangle_gltf();
  document["accessors"][0]["byteOffset"] = kWrappingOffset;
  expect_unusable(document, "POSITION whose elements end past their buffer view", "/accessors/0");
  // The same wrap through the view's offset, and through a strided view.
  document = triangle_gltf();
  document["bufferViews"][0]["byteOffset"] = kWrappingOffset;
  expect_unusable(document, "POSITION in a buffer view that ends past its buffer", "/bufferViews/0");
  document = triangle_gltf();
  document["bufferViews"][0]["byteStride"] = 12;
  document["accessors"][0]["byteOffset"] = ~std::uint64_t{0} - 19;
  expect_unusable(document, "POSITION whose elements end past their buffer view");
}

TEST_F(GltfBounds, AWrappingOffsetIsRefusedInIndexAccessors) {
  json document = triangle_gltf();
  document["accessors"][1]["byteOffset"] = ~std::uint64_t{0} - 1;  // Three shorts end at 2^64 + 4.
  expect_unusable(document, "indices whose elements end past their buffer view", "/accessors/1");
  document = triangle_gltf();
  document["bufferViews"][1]["byteOffset"] = ~std::uint64_t{0} - 1;
  expect_unusable(document, "indices in a buffer view that ends past its buffer", "/bufferViews/1");
}

TEST_F(GltfBounds, AnAccessorOutsideItsViewIsRefused) {
  json document = triangle_gltf();
  document["accessors"][0]["byteOffset"] = 4;  // 4 + 36 > the view's 36.
  expect_unusable(document, "POSITION whose elements end past their buffer view");
  document = triangle_gltf();
  document["accessors"][1]["count"] = 6;  // 12 bytes of a 6-byte view.
  expect_unusable(document, "indices whose elements end past their buffer view");
}

TEST_F(GltfBounds, AViewOutsideItsBufferIsRefused) {
  json document = triangle_gltf();
  document["bufferViews"][1]["byteOffset"] = 40;  // 40 + 6 > the buffer's 44.
  expect_unusable(document, "indices in a buffer view that ends past its buffer");
}

TEST_F(GltfBounds, StridesFollowTheSchema) {
  // tinygltf refuses strides outside the schema's 4..252 in steps of 4;
  // phongc one shorter than the element (VEC3 floats: 12 bytes).
  const std::vector<std::pair<int, std::uint16_t>> strides{{2, diag::MeshParseFailed::def.id},
                                                           {6, diag::MeshParseFailed::def.id},
                                                           {256, diag::MeshParseFailed::def.id},
                                                           {8, diag::MeshUnusable::def.id}};
  for (const auto& [stride, id] : strides) {
    json document = triangle_gltf();
    document["bufferViews"][0]["byteStride"] = stride;
    expect_unusable(document, "byteStride", id);
  }
}

TEST_F(GltfBounds, IndicesStayBelowTheVertexCount) {
  std::string bytes = triangle_bytes();
  bytes[40] = 3;  // The third index: 3 of 3 vertices.
  write(temp_.path() / "triangle.bin", bytes);
  expect_unusable(triangle_gltf("triangle.bin"), "has the index 3 but 3 vertices", "/accessors/1");
}

TEST_F(GltfBounds, CountsOverTheLimitsAreRefusedBeforeReading) {
  json document = triangle_gltf();
  document["accessors"][0]["count"] = kMaxMeshVertices + 1;
  expect_unusable(document, "more than 1048576 vertices", diag::MeshOverLimit::def.id, "/accessors/0/count");
  document = triangle_gltf();
  document["accessors"][1]["count"] = kMaxMeshCorners + 1;
  expect_unusable(document, "more than 6291456 indices", diag::MeshOverLimit::def.id);
}

TEST_F(GltfBounds, SharedNodesCannotMakeTheWalkExponential) {
  // Node i has node i + 1 as both children: 2^40 paths to the last node.
  json document = triangle_gltf();
  document["nodes"] = json::array();
  for (int i = 0; i < 40; ++i) document["nodes"].push_back({{"children", {i + 1, i + 1}}});
  document["nodes"].push_back({{"mesh", 0}});
  expect_unusable(document, "more than 65536 node and primitive instances", diag::MeshOverLimit::def.id);
}

TEST_F(GltfBounds, TheJsonIsBoundedBeforeTinygltfParsesIt) {
  // tinygltf recurses per level (this overflowed its stack) and keeps each
  // value twice: nesting and values are counted in the text first.
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  const fs::path path = write(temp_.path() / "deep.gltf", R"({"asset": {"version": "2.0"},)"
                                                          "\n"
                                                          R"("extras": )" +
                                                              deep + "}");
  auto mesh = load_mesh_file(path);
  expect_refused(mesh, diag::TooDeep::def.id, path, "at most 64 nested");
  EXPECT_EQ(mesh.errors()[0].location.line, 2);
  std::string many = R"({"asset": {"version": "2.0"}, "extras": [0)";
  for (std::size_t i = 0; i < kMaxGltfJsonValues; ++i) many += ",0";
  const fs::path wide = write(temp_.path() / "wide.gltf", many + "]}");
  expect_refused(load_mesh_file(wide), diag::MeshOverLimit::def.id, wide, "more than 1048576 JSON values");
  // Brackets, commas and colons inside strings are not values.
  json document = triangle_gltf();
  document["extras"] = std::string(kMaxGltfJsonValues + 1, '[') + "\"\\,:{";
  const fs::path strings = write(temp_.path() / "strings.gltf", document.dump());
  EXPECT_TRUE(load_mesh_file(strings).ok());
}

class ObjLimits : public ::testing::Test {
 protected:
  fs::path obj(const std::string& text) const { return write(temp_.path() / "mesh.obj", text); }
  testing_support::TempDir temp_;
};

// A convex polygon of `corners` corners on the unit circle, as one face.
std::string polygon_obj(std::size_t corners) {
  std::string text;
  for (std::size_t i = 0; i < corners; ++i) {
    const double a = 6.283185307179586 * static_cast<double>(i) / static_cast<double>(corners);
    text += fmt::format("v {} {} 0\n", std::cos(a), std::sin(a));
  }
  text += "\n  f";
  for (std::size_t i = 1; i <= corners; ++i) {
    text += ' ';
    text += std::to_string(i);
  }
  return text + "\n";
}

TEST_F(ObjLimits, AFaceAtTheCornerLimitIsTriangulated) {
  auto mesh = load_mesh_file(obj(polygon_obj(kMaxObjFaceCorners)));
  ASSERT_TRUE(mesh.ok()) << format(mesh.errors());
  EXPECT_EQ(mesh->triangles(), kMaxObjFaceCorners - 2);
}

TEST_F(ObjLimits, AFaceOfTooManyCornersIsRefusedBeforeTriangulation) {
  // Ear clipping 120,000 corners would take minutes; the count stops it first.
  const fs::path path = obj(polygon_obj(120000));
  auto mesh = load_mesh_file(path);
  expect_refused(mesh, diag::MeshOverLimit::def.id, path, "a face of 120000 corners; allowed: at most 256 corners");
  EXPECT_EQ(mesh.errors()[0].location.line, 120002);  // After the vertices and a blank line.
  EXPECT_EQ(mesh.errors()[0].location.column, 3);
  // Lines may end in a lone "\r" (tinyobjloader reads them so): counted alike.
  std::string text = polygon_obj(300);
  for (char& c : text) c = c == '\n' ? '\r' : c;
  expect_refused(load_mesh_file(obj(text)), diag::MeshOverLimit::def.id, path, "a face of 300 corners");
}

TEST_F(ObjLimits, CountsOverTheLimitsAreRefusedBeforeParsing) {
  std::string positions;
  for (std::size_t i = 0; i <= kMaxMeshVertices; ++i) positions += "v 0 0 0\n";
  const fs::path path = obj(positions + "f 1 2 3\n");
  expect_refused(load_mesh_file(path), diag::MeshOverLimit::def.id, path, "1048577 positions (v lines)");
  std::string quads = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
  for (std::size_t i = 0; i <= kMaxMeshTriangles / 2; ++i) quads += "f 1 2 3 4\n";
  expect_refused(load_mesh_file(obj(quads)), diag::MeshOverLimit::def.id, path, "2097154 triangles");
}

TEST_F(ObjLimits, EveryKindOfLineTinyobjloaderKeepsIsCounted) {
  // Lines that make no triangle still cost tinyobjloader memory each.
  const auto repeated = [](const std::string& line, std::size_t times) {
    std::string text;
    for (std::size_t i = 0; i < times; ++i) text += line;
    return text;
  };
  const fs::path path = obj("");
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const std::vector<std::pair<std::string, std::string>> cases{
      {repeated("f 1\n", kMaxMeshTriangles), "2097153 faces, lines and point lists"},
      {repeated("p 1\n", kMaxMeshTriangles), "2097153 faces, lines and point lists"},
      {repeated("l 1 2 3 1 2 3\n", kMaxMeshCorners / 6 + 1), "corners of faces, lines and points"},
      {repeated("vw 0\n", kMaxMeshVertices + 1), "1048577 vertex weights (vw lines)"},
      {repeated("usemtl x\n", kMaxObjGroups / 2) + repeated("g x\n", kMaxObjGroups / 2 + 1),
       "65537 g, o, usemtl and mtllib lines"},
  };
  for (const auto& [lines, words] : cases)
    expect_refused(load_mesh_file(obj(triangle + lines)), diag::MeshOverLimit::def.id, path, words);
}

TEST_F(ObjLimits, TagLinesAreRefusedBeforeParsing) {
  // Each asks tinyobjloader for 8192 ints, floats and strings, which it then
  // copies into every shape: a file of a few KiB would take gigabytes.
  std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  for (int i = 0; i < 20; ++i) text += "  t a 8192/8192/8192\n";
  const fs::path path = obj(text);
  auto mesh = load_mesh_file(path);
  expect_refused(mesh, diag::MeshUnusable::def.id, path, "has a tag line ('t')");
  EXPECT_EQ(mesh.errors()[0].location.line, 5);
  EXPECT_EQ(mesh.errors()[0].location.column, 3);
  // A word that only starts with "t" is no tag line: tinyobjloader ignores it.
  EXPECT_TRUE(load_mesh_file(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\ntag a 1/1/1\n")).ok());
}

TEST_F(ObjLimits, NamesOnGroupAndMaterialLibraryLinesAreCounted) {
  // One line of many short names: a string (and for mtllib a warning) each.
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::string names;
  for (std::size_t i = 0; i <= kMaxObjGroupNames; ++i) names += " a";
  const fs::path path = obj("");
  for (const std::string keyword : {"g", "mtllib"})
    expect_refused(load_mesh_file(obj(triangle + keyword + names + "\n")), diag::MeshOverLimit::def.id, path,
                   "65537 names on g and mtllib lines");
  EXPECT_TRUE(load_mesh_file(obj(triangle + "mtllib a.mtl b.mtl\ng left arm\n")).ok());
}

TEST_F(ObjLimits, DistinctCornersOverTheVertexLimitAreRefused) {
  // Few positions, but each corner a new (position, uv) pair.
  std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const std::size_t uvs = kMaxMeshVertices / 3 + 1;
  for (std::size_t i = 0; i < uvs; ++i) text += "vt 0 0\n";
  for (std::size_t i = 0; i < uvs; ++i) {
    const std::string t = std::to_string(i + 1);
    text += "f 1/" + t + " 2/" + t + " 3/" + t + "\n";
  }
  text += "f 1/1 2/2 3/3\nf 1/2 2/3 3/4\n";
  const fs::path path = obj(text);
  expect_refused(load_mesh_file(path), diag::MeshOverLimit::def.id, path, "more than 1048576 vertices");
}

TEST(MeshBytes, ReadsFromMemoryAndOpensOnlyTheGltfsReferences) {
  const testing_support::TempDir temp;
  write(temp.path() / "triangle.bin", triangle_bytes());
  // The glTF itself need not exist: its folder is where its references live.
  auto mesh = load_mesh_bytes(triangle_gltf("triangle.bin").dump(), temp.path() / "absent.gltf");
  ASSERT_TRUE(mesh.ok()) << format(mesh.errors());
  EXPECT_EQ(mesh->name, (temp.path() / "absent.gltf").string());
  auto obj = load_mesh_bytes("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "in_memory.obj");
  ASSERT_TRUE(obj.ok()) << format(obj.errors());
  auto large = load_mesh_bytes(std::string(kMaxMeshFileBytes + 1, ' '), "large.obj");
  ASSERT_FALSE(large.ok());
  EXPECT_EQ(large.errors()[0].id, diag::InputTooLarge::def.id);
}

}  // namespace
}  // namespace phongc
