#include "common/limits.h"
#include "load/checker.h"
#include "load/load.h"
#include "load/read_file.h"

namespace phongc {
namespace {

using load::Bound;
using load::Checker;
using load::member;
using load::pointer_child;
using nlohmann::json;

// Missing optional keys keep `out` as it was.
void read_float3(Checker& c, const json& object, const std::string& pointer, std::string_view key, Bound bound,
                 std::string_view names, std::array<float, 3>& out) {
  const json* value = member(object, key);
  if (value == nullptr) return;
  if (auto xyz = c.triple(*value, pointer_child(pointer, key), bound, names))
    for (std::size_t i = 0; i < 3; ++i) out[i] = static_cast<float>((*xyz)[i]);
}

void read_samples(Checker& c, const json& value, SampleSet& set) {
  const std::string pointer = "/samples";
  if (!c.array(value, pointer, "an array of samples")) return;
  if (value.size() > kMaxSamples) {
    c.error<diag::TooManySamples>(pointer, value.size(), kMaxSamples);
    return;
  }
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string sample_pointer = pointer_child(pointer, i);
    const json& sample_json = value[i];
    if (!c.object(sample_json, sample_pointer, "a sample object", {"position", "normal", "color"},
                  {"position", "normal"}))
      continue;
    Sample sample;
    read_float3(c, sample_json, sample_pointer, "position", Bound::any, "[x, y, z]", sample.position);
    read_float3(c, sample_json, sample_pointer, "normal", Bound::any, "[x, y, z]", sample.normal);
    read_float3(c, sample_json, sample_pointer, "color", Bound::non_negative, "[r, g, b]", sample.color);
    set.samples.push_back(sample);
  }
}

}  // namespace

Result<SampleSet> load_samples(std::string_view text, const std::string& file_name) {
  load::LocatedJson document = load::parse_located(text);
  Checker c(document, text, file_name, /*float32=*/true);
  if (!document.complete) return c.diagnostics();

  SampleSet set;
  const json& root = document.root;
  if (c.object(root, "", "a samples object", {"$schema", "camera", "samples"}, {"samples"})) {
    c.schema_reference(root);
    if (const json* v = member(root, "camera"))
      if (auto camera = c.triple(*v, "/camera", Bound::any, "[x, y, z]")) set.camera = *camera;
    if (const json* v = member(root, "samples")) read_samples(c, *v, set);
  }
  if (!c.ok()) return c.diagnostics();
  return set;
}

Result<SampleSet> load_samples_file(const std::filesystem::path& path) {
  return load::parse_file(path, kMaxSamplesFileBytes, load_samples);
}

}  // namespace phongc
