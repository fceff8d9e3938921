// The mesh and texture readers: any bytes give a mesh (or decoded image) or
// located diagnostics. The input is read as what it looks like: a PNG by its
// signature, a .glb by its magic, a .gltf when it starts with '{', else an
// OBJ. A glTF lies in a folder of its own holding a.bin, sub/b.bin and
// out.bin, a link to a file beside the folder, which it may never read.
#include <stdlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "fuzz.h"
#include "image/png.h"
#include "mesh/mesh.h"

namespace {

namespace fs = std::filesystem;

// A new temporary folder, removed when the process exits (a crash leaves
// it, named for what it is).
class Folder {
 public:
  Folder() {
    std::string pattern = (fs::temp_directory_path() / "phongc_fuzz_meshes_XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) phongc::fuzz::finding("cannot make the fuzz target's folder");
    root_ = pattern;
    write(root_ / "secret.bin", std::string(64, 's'));
    write(folder() / "a.bin", pattern_bytes(64));
    write(folder() / "sub" / "b.bin", pattern_bytes(48));
    fs::create_symlink(root_ / "secret.bin", folder() / "out.bin");
  }
  ~Folder() {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  fs::path folder() const { return root_ / "scene"; }

 private:
  static void write(const fs::path& path, const std::string& bytes) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << bytes;
  }
  // Small floats and indices alike: bytes 0, 1, 2, ... as little-endian words.
  static std::string pattern_bytes(std::size_t size) {
    std::string bytes(size, '\0');
    for (std::size_t i = 0; i < size; i += 4) bytes[i] = static_cast<char>(i / 4 % 3);
    return bytes;
  }
  fs::path root_;
};

const Folder& folder() {
  static const Folder instance;
  return instance;
}

const char* mesh_name(std::string_view bytes) {
  if (bytes.starts_with("glTF")) return "fuzz.glb";
  const auto first = bytes.find_first_not_of(" \t\r\n");
  return first != std::string_view::npos && bytes[first] == '{' ? "fuzz.gltf" : "fuzz.obj";
}

void read_png(const std::string& bytes) {
  auto image = phongc::image::decode_png(bytes, "fuzz.png");
  if (!phongc::fuzz::accepted(image, "decode_png failed without a diagnostic")) return;
  if (image->width == 0 || image->height == 0 || image->rgba.size() != std::size_t{image->width} * image->height * 4)
    phongc::fuzz::finding("a decoded image whose size does not match its pixels");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(phongc::fuzz::text(data, size));
  if (bytes.starts_with("\x89PNG")) {
    read_png(bytes);
    return 0;
  }
  phongc::fuzz::accepted(phongc::load_mesh_bytes(bytes, folder().folder() / mesh_name(bytes)),
                         "load_mesh_bytes failed without a diagnostic");
  return 0;
}
