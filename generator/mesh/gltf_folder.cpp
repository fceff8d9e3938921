#include "gltf_folder.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "common/limits.h"
#include "common/printable.h"
#include "load/read_file.h"
#include "mesh/mesh.h"

namespace phongc::mesh_detail {
namespace fs = std::filesystem;

namespace {

fs::path resolved_folder(const fs::path& gltf) {
  std::error_code error;
  const fs::path absolute = fs::absolute(gltf, error);
  const fs::path folder = fs::weakly_canonical(absolute.parent_path(), error);
  return error ? absolute.parent_path().lexically_normal() : folder;
}

bool has_parent_step(const fs::path& relative) {
  return std::any_of(relative.begin(), relative.end(), [](const fs::path& part) { return part == ".."; });
}

// Closes the descriptor it holds.
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

GltfFolder::GltfFolder(const fs::path& gltf) : file_(gltf.string()), folder_(resolved_folder(gltf)) {
  base_ = folder_.string();
  if (base_.empty() || base_.back() != '/') base_ += '/';
}

tinygltf::FsCallbacks GltfFolder::callbacks() {
  return {&GltfFolder::file_exists, &GltfFolder::expand_path, &GltfFolder::read_whole_file,
          &GltfFolder::write_whole_file, this};
}

// tinygltf joins each URI to the base directory, and failing that to ".":
// only the first is ours; the second (the working directory) is never read.
std::optional<fs::path> GltfFolder::resolve(const std::string& joined) {
  if (joined.compare(0, base_.size(), base_) != 0) return std::nullopt;
  const std::string uri = joined.substr(base_.size());
  if (uri.empty()) return std::nullopt;
  if (uri.front() == '/') return refuse(uri, "an absolute path");
  if (has_parent_step(uri)) return refuse(uri, "a path that climbs with '..'");
  std::error_code error;
  const fs::path resolved = fs::weakly_canonical(folder_ / uri, error);
  if (error) return std::nullopt;
  if (!inside(resolved))
    return refuse(uri, fmt::format("which resolves to '{}', outside the glTF's folder", printable(resolved.string())));
  return resolved;
}

// By whole components: /x/scene-other is not inside /x/scene. The folder
// itself is (and then refused on reading, as not a regular file).
bool GltfFolder::inside(const fs::path& resolved) const {
  return std::mismatch(folder_.begin(), folder_.end(), resolved.begin(), resolved.end()).first == folder_.end();
}

std::optional<fs::path> GltfFolder::refuse(const std::string& uri, std::string why) {
  if (!refusal_) refusal_ = Refusal{uri, make<diag::GltfReferenceRefused>(printable(uri), std::move(why)).in(file_)};
  return std::nullopt;
}

// The file opened without following a last link (the check above saw none)
// and without blocking (a FIFO), read only when regular and only within
// what is left of kMaxGltfReferencedBytes.
bool GltfFolder::read(const fs::path& file, std::vector<unsigned char>& out, std::string& error) {
  Descriptor d{::open(file.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC)};
  struct stat status {};
  if (d.fd < 0 || ::fstat(d.fd, &status) != 0) {
    error = std::strerror(errno);
    return false;
  }
  if (!S_ISREG(status.st_mode)) {
    error = "not a regular file";
    return false;
  }
  const std::size_t allowed = kMaxGltfReferencedBytes - bytes_read_;
  auto bytes = load::read_file(d.fd, allowed, file.string());
  if (!bytes) {
    if (bytes.errors().front().id == diag::InputTooLarge::def.id) {
      // Not one reference's fault: the refusal names no URI.
      if (!refusal_)
        refusal_ =
            Refusal{"", over_limit(fmt::format("more than {} bytes in the files it names", kMaxGltfReferencedBytes),
                                   fmt::format("{} bytes of buffers and images", kMaxGltfReferencedBytes), file_)};
      error = "over the limit";
    } else {
      error = bytes.errors().front().message;
    }
    return false;
  }
  out.assign(bytes->begin(), bytes->end());
  bytes_read_ += out.size();
  return true;
}

bool GltfFolder::file_exists(const std::string& joined, void* self) {
  const auto resolved = static_cast<GltfFolder*>(self)->resolve(joined);
  std::error_code error;
  return resolved && fs::exists(*resolved, error);
}

// No expansion ("~", variables): a URI names a file as written.
std::string GltfFolder::expand_path(const std::string& path, void*) { return path; }

bool GltfFolder::read_whole_file(std::vector<unsigned char>* out, std::string* error, const std::string& joined,
                                 void* self) {
  auto& folder = *static_cast<GltfFolder*>(self);
  const auto resolved = folder.resolve(joined);
  if (!resolved) {
    *error = "refused";
    return false;
  }
  return folder.read(*resolved, *out, *error);
}

bool GltfFolder::write_whole_file(std::string* error, const std::string&, const std::vector<unsigned char>&, void*) {
  *error = "phongc writes no glTF files";
  return false;
}

}  // namespace phongc::mesh_detail
