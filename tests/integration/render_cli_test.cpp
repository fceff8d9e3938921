// phongc render through the executable: the picture, the raw pixels and the
// heatmap, all or nothing, and its verdict line and exit status.
#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

#include "support/cli_fixture.h"

namespace phongc::testing_support {
namespace {

struct Decoded {
  bool ok = false;
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

// Reads a PNG fully with libpng's simplified API: what a viewer would do.
Decoded decode_png(const std::string& bytes) {
  Decoded d;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) return d;
  image.format = PNG_FORMAT_RGBA;
  d.rgba.resize(PNG_IMAGE_SIZE(image));
  d.ok = png_image_finish_read(&image, nullptr, d.rgba.data(), 0, nullptr) != 0;
  d.width = image.width;
  d.height = image.height;
  return d;
}

std::set<std::string> keys(const nlohmann::json& object) {
  std::set<std::string> out;
  for (const auto& item : object.items()) out.insert(item.key());
  return out;
}

TEST_F(Cli, RenderWritesThePictureTheRawPixelsAndTheHeatmap) {
  const Outcome o = phongc("render " + example("studio") + " -o " + (dir_ / "studio.png").string() + " --raw " +
                           (dir_ / "studio.json").string() + " --diff " + (dir_ / "studio-diff.png").string() +
                           " --width 64 --height 48");
  ASSERT_EQ(o.status, 0) << o.out << o.err;
  EXPECT_EQ(o.out.rfind("PASS ", 0), 0u) << o.out;
  EXPECT_NE(o.out.find("64x48 sphere"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("pixels covered, max abs error"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("of bound"), std::string::npos) << o.out;

  const Decoded picture = decode_png(read_file(dir_ / "studio.png"));
  ASSERT_TRUE(picture.ok);
  EXPECT_EQ(picture.width, 64u);
  EXPECT_EQ(picture.height, 48u);
  EXPECT_EQ(picture.rgba[3], 0) << "the background is transparent";
  EXPECT_EQ(picture.rgba[(24 * 64 + 32) * 4 + 3], 255) << "the sphere is opaque";

  const auto raw = nlohmann::json::parse(read_file(dir_ / "studio.json"));
  EXPECT_EQ(keys(raw), (std::set<std::string>{"width", "height", "device", "precision", "pixels"}));
  EXPECT_EQ(raw["width"], 64);
  EXPECT_EQ(raw["height"], 48);
  EXPECT_EQ(raw["precision"], "fp32");
  EXPECT_FALSE(raw["device"].get<std::string>().empty()) << "names the device, whichever it is";
  ASSERT_GT(raw["pixels"].size(), 100u);
  std::size_t opaque = 0;
  for (std::size_t i = 0; i < picture.rgba.size(); i += 4) opaque += picture.rgba[i + 3] == 255;
  EXPECT_EQ(raw["pixels"].size(), opaque) << "covered pixels only, each opaque in the picture";
  for (const auto& p : raw["pixels"]) {
    ASSERT_EQ(keys(p), (std::set<std::string>{"x", "y", "position", "normal", "color", "reference"})) << p;
    EXPECT_EQ(p["position"].size(), 3u);
    EXPECT_EQ(p["color"].size(), 3u);
  }

  const Decoded heatmap = decode_png(read_file(dir_ / "studio-diff.png"));
  ASSERT_TRUE(heatmap.ok);
  EXPECT_GT(heatmap.width, 64u) << "the legend beside the picture";
  EXPECT_GT(heatmap.height, 48u) << "the title above it";
  for (std::size_t i = 3; i < heatmap.rgba.size(); i += 4) ASSERT_EQ(heatmap.rgba[i], 255) << "opaque";
  // The picture's covered pixels are coloured, in the bottom left corner.
  const std::size_t top = heatmap.height - 48;
  const std::uint8_t* centre = &heatmap.rgba[((top + 24) * heatmap.width + 32) * 4];
  EXPECT_NE(std::max({centre[0], centre[1], centre[2]}) - std::min({centre[0], centre[1], centre[2]}), 0)
      << "not the grey of an uncovered pixel";
}

TEST_F(Cli, RenderHeatmapsOnEachScaleAreTheSameBytesRunToRun) {
  const std::string base =
      "render " + example("studio") + " -o " + (dir_ / "s.png").string() + " --width 40 --height 40";
  std::set<std::string> different;
  for (const char* scale : {"bound-log", "bound-linear", "lsb8"}) {
    std::string bytes[2];
    for (std::string& b : bytes) {
      const Outcome o = phongc(base + " --diff " + (dir_ / "d.png").string() + " --diff-scale " + scale);
      ASSERT_EQ(o.status, 0) << o.err;
      b = read_file(dir_ / "d.png");
    }
    EXPECT_EQ(bytes[0], bytes[1]) << scale;
    EXPECT_TRUE(decode_png(bytes[0]).ok) << scale;
    different.insert(bytes[0]);
  }
  EXPECT_EQ(different.size(), 3u) << "each scale its own picture";
  const Outcome wrong = phongc(base + " --diff " + (dir_ / "d.png").string() + " --diff-scale linear");
  EXPECT_EQ(wrong.status, 2);
  EXPECT_NE(wrong.err.find("bound-log"), std::string::npos) << wrong.err;
}

TEST_F(Cli, RenderFovAutoFramesTheMeshAndSaysSo) {
  const std::string base =
      "render " + example("studio") + " -o " + (dir_ / "s.png").string() + " --width 32 --height 32";
  const Outcome framed = phongc(base + " --fov auto");
  ASSERT_EQ(framed.status, 0) << framed.err;
  EXPECT_NE(framed.err.find("phongc: note: --fov auto: "), std::string::npos) << framed.err;
  EXPECT_NE(framed.err.find("degrees frame the mesh from the scene's camera"), std::string::npos) << framed.err;
  const Outcome plain = phongc(base + " --fov 30");
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_EQ(plain.err.find("note:"), std::string::npos) << plain.err;
  for (const char* bad : {"0", "180", "wide", "45deg", "nan"}) {
    const Outcome refused = phongc(base + " --fov " + bad);
    EXPECT_EQ(refused.status, 2) << bad;
    EXPECT_NE(refused.err.find("--fov " + std::string(bad) + ": expected degrees"), std::string::npos) << refused.err;
    EXPECT_NE(refused.err.find("[P1301]"), std::string::npos) << refused.err;
  }
}

TEST_F(Cli, RenderSaysWhenAMeshHadNoNormals) {
  const std::string data = (fs::path(PHONGC_SOURCE_DIR) / "tests" / "mesh" / "data").string();
  const std::string base =
      "render " + example("studio") + " -o " + (dir_ / "m.png").string() + " --width 32 --height 32";
  const Outcome flat = phongc(base + " --mesh " + data + "/tetrahedron.obj");
  ASSERT_EQ(flat.status, 0) << flat.err;
  EXPECT_NE(flat.err.find("tetrahedron.obj: note: the mesh has no normals: face normals used (flat shading)"),
            std::string::npos)
      << flat.err;
  const Outcome given = phongc(base + " --mesh " + data + "/cube.obj");
  ASSERT_EQ(given.status, 0) << given.err;
  EXPECT_EQ(given.err.find("note:"), std::string::npos) << given.err;
}

TEST_F(Cli, RenderOfATexturedSceneOnAMeshFileGivesUvs) {
  const std::string mesh = (fs::path(PHONGC_SOURCE_DIR) / "tests" / "mesh" / "data" / "cube.obj").string();
  const Outcome o = phongc("render " + example("textured") + " --mesh " + mesh + " -o " + (dir_ / "t.png").string() +
                           " --raw " + (dir_ / "t.json").string() + " --width 32 --height 32 --precision fp64");
  ASSERT_EQ(o.status, 0) << o.out << o.err;
  const auto raw = nlohmann::json::parse(read_file(dir_ / "t.json"));
  EXPECT_EQ(raw["precision"], "fp64");
  ASSERT_FALSE(raw["pixels"].empty());
  for (const auto& p : raw["pixels"])
    ASSERT_EQ(keys(p), (std::set<std::string>{"x", "y", "position", "normal", "uv", "color", "reference"})) << p;
}

TEST_F(Cli, RenderWithATextureFromAPngAndValuesFromAnotherScene) {
  // phongc's own picture as the texture: each texel c / 255.
  const std::string texture = (dir_ / "texture.png").string();
  ASSERT_EQ(phongc("render " + example("studio") + " -o " + texture + " --width 16 --height 16").status, 0);
  const Outcome o =
      phongc("render " + example("textured") + " --texture 1=" + texture + " -o " + (dir_ / "t.png").string() +
             " --raw " + (dir_ / "t.json").string() + " --width 32 --height 32");
  ASSERT_EQ(o.status, 0) << o.out << o.err;
  EXPECT_EQ(o.out.rfind("PASS ", 0), 0u) << o.out;
  // Only the binding the shader samples.
  const Outcome wrong =
      phongc("render " + example("textured") + " --texture 3=" + texture + " -o " + (dir_ / "u.png").string());
  EXPECT_EQ(wrong.status, 2);
  EXPECT_NE(wrong.err.find("allowed: binding 1"), std::string::npos) << wrong.err;
  // A scene of light counts renders with --values.
  const fs::path counts = write("counts.json", R"({"camera": [0, 0, 5], "material": {"diffuse": 0.8},
    "point_lights": {"count": 2}})");
  const fs::path values = write("values.json", R"({"camera": [0, 0, 5], "material": {"diffuse": 0.8},
    "point_lights": [{"position": [2, 2, 2], "diffuse": [1, 1, 1]}, {"position": [-2, 0, 2], "diffuse": [0, 1, 0]}]})");
  const std::string out = " -o " + (dir_ / "c.png").string() + " --width 32 --height 32";
  EXPECT_EQ(phongc("render " + counts.string() + out).status, 2);
  const Outcome filled = phongc("render " + counts.string() + out + " --values " + values.string());
  EXPECT_EQ(filled.status, 0) << filled.err;
}

TEST_F(Cli, CheckAlsoRendersEachScene) {
  const Outcome o = phongc("check " + example("studio") + " " + example("textured"));
  ASSERT_EQ(o.status, 0) << o.out << o.err;
  EXPECT_NE(o.out.find("PASS " + example("textured") + ": "), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("; rendered 64x64: sphere "), std::string::npos) << o.out;
  EXPECT_NE(o.out.find(" pixels, floor "), std::string::npos) << o.out;
  const Outcome skipped = phongc("check --no-render " + example("studio"));
  ASSERT_EQ(skipped.status, 0) << skipped.err;
  EXPECT_EQ(skipped.out.find("rendered"), std::string::npos) << skipped.out;
}

TEST_F(Cli, RenderRefusalsWriteNothing) {
  const std::string out = (dir_ / "x.png").string();
  // A mesh phongc does not read, a mesh file that is not there, a size out of range.
  EXPECT_EQ(phongc("render " + example("studio") + " -o " + out + " --mesh model.stl").status, 2);
  EXPECT_EQ(phongc("render " + example("studio") + " -o " + out + " --mesh " + (dir_ / "none.obj").string()).status, 2);
  EXPECT_EQ(phongc("render " + example("studio") + " -o " + out + " --width 0").status, 2);
  // The raw output is the scene.
  const Outcome same = phongc("render " + example("studio") + " -o " + out + " --raw " + example("studio"));
  EXPECT_EQ(same.status, 2) << same.err;
  EXPECT_NE(same.err.find("P1302"), std::string::npos) << same.err;
  // A textured scene on a mesh without uvs.
  const std::string tetra = (fs::path(PHONGC_SOURCE_DIR) / "tests" / "mesh" / "data" / "tetrahedron.obj").string();
  const Outcome no_uvs = phongc("render " + example("textured") + " -o " + out + " --mesh " + tetra);
  EXPECT_EQ(no_uvs.status, 2) << no_uvs.err;
  EXPECT_NE(no_uvs.err.find("P1125"), std::string::npos) << no_uvs.err;
  EXPECT_EQ(files_in_dir(), 0u);
}

}  // namespace
}  // namespace phongc::testing_support
