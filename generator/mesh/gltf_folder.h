#pragma once
// The files a glTF may make tinygltf read: only those inside the glTF's own
// folder, named by a relative path without "..", after resolving links.
// tinygltf opens files only through the callbacks this installs, so nothing
// else is ever read (not its fallback search of the working directory, not
// an absolute path, not a link out of the folder, not a FIFO or a device).
#include <tiny_gltf.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.h"

namespace phongc::mesh_detail {

class GltfFolder {
 public:
  // `gltf` names the glTF file (which need not exist); its folder is the
  // one it lies in, with links resolved.
  explicit GltfFolder(const std::filesystem::path& gltf);
  GltfFolder(const GltfFolder&) = delete;
  GltfFolder& operator=(const GltfFolder&) = delete;

  // What tinygltf is given as its base directory, and the callbacks to
  // install (they point at this object).
  const std::string& base() const { return base_; }
  tinygltf::FsCallbacks callbacks();

  // The first reference refused (GltfReferenceRefused, or MeshOverLimit for
  // the bytes read in all), naming the glTF; `uri` as tinygltf decoded it.
  struct Refusal {
    std::string uri;
    Diagnostic diagnostic;
  };
  const std::optional<Refusal>& refusal() const { return refusal_; }

 private:
  std::optional<std::filesystem::path> resolve(const std::string& joined);
  bool inside(const std::filesystem::path& resolved) const;
  std::optional<std::filesystem::path> refuse(const std::string& uri, std::string why);
  bool read(const std::filesystem::path& file, std::vector<unsigned char>& out, std::string& error);

  static bool file_exists(const std::string& joined, void* self);
  static std::string expand_path(const std::string& path, void*);
  static bool read_whole_file(std::vector<unsigned char>* out, std::string* error, const std::string& joined,
                              void* self);
  static bool write_whole_file(std::string* error, const std::string&, const std::vector<unsigned char>&, void*);

  std::string file_;              // The glTF, for diagnostics.
  std::filesystem::path folder_;  // Absolute, links resolved.
  std::string base_;              // folder_ ending in '/'.
  std::size_t bytes_read_ = 0;    // Of every file read so far.
  std::optional<Refusal> refusal_;
};

}  // namespace phongc::mesh_detail
