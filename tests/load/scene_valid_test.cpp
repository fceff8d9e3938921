#include <gtest/gtest.h>

#include <filesystem>

#include "load/load.h"

namespace phongc {
namespace {

namespace fs = std::filesystem;

Scene load_ok(std::string_view text, const std::string& file_name = "s.json") {
  Result<Scene> scene = load_scene(text, file_name);
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : format(scene.errors()));
  return scene.ok() ? *scene : Scene{};
}

TEST(SceneValid, EveryExampleLoads) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(PHONGC_SOURCE_DIR) / "examples")) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    Result<Scene> scene = load_scene_file(entry.path());
    ASSERT_TRUE(scene.ok()) << format(scene.errors());
    EXPECT_EQ(scene->name, entry.path().stem().string());
  }
  EXPECT_GE(count, 6);
}

TEST(SceneValid, StudioValuesLandInTheirFields) {
  Result<Scene> loaded = load_scene_file(fs::path(PHONGC_SOURCE_DIR) / "examples" / "studio.json");
  ASSERT_TRUE(loaded.ok()) << format(loaded.errors());
  const Scene& s = *loaded;
  EXPECT_EQ(s.name, "studio");
  EXPECT_EQ(s.ambient, (Rgb{0.05, 0.05, 0.05}));
  EXPECT_EQ(s.camera, (Vec3{0, 0, 5}));
  EXPECT_EQ(s.material.ambient.value, (Rgb{0.2, 0.2, 0.2}));
  EXPECT_FALSE(s.material.ambient.rgb);
  EXPECT_EQ(s.material.diffuse.value, (Rgb{0.7, 0.6, 0.5}));
  EXPECT_TRUE(s.material.diffuse.rgb);
  EXPECT_EQ(s.material.specular.value, (Rgb{0.5, 0.5, 0.5}));
  EXPECT_EQ(s.material.shininess, 32);
  EXPECT_EQ(std::get<Rgb>(s.material.color), (Rgb{1, 0.5, 0.2}));
  ASSERT_EQ(s.directional_lights.size(), 1u);
  EXPECT_EQ(s.directional_lights[0].direction, (Vec3{-1, -1, -1}));
  EXPECT_EQ(s.directional_lights[0].diffuse, (Rgb{1, 1, 1}));
  EXPECT_EQ(s.directional_lights[0].specular, (Rgb{1, 1, 1}));
  ASSERT_EQ(s.point_lights.size(), 1u);
  EXPECT_EQ(s.point_lights[0].position, (Vec3{2, 2, 2}));
  EXPECT_EQ(s.point_lights[0].ambient, (Rgb{0.01, 0.01, 0.01}));
  EXPECT_EQ(s.point_lights[0].diffuse, (Rgb{4, 4, 4}));
  EXPECT_EQ(s.point_lights[0].specular, (Rgb{2, 2, 2}));
}

TEST(SceneValid, Defaults) {
  Scene s = load_ok(R"({"camera": [1, -2, 3.5], "material": {}})", "minimal.json");
  EXPECT_EQ(s.name, "minimal");
  EXPECT_EQ(s.ambient, (Rgb{0, 0, 0}));
  EXPECT_EQ(s.camera, (Vec3{1, -2, 3.5}));
  EXPECT_EQ(s.material.ambient.value, (Rgb{0, 0, 0}));
  EXPECT_FALSE(s.material.ambient.rgb);
  EXPECT_FALSE(s.material.diffuse.rgb);
  EXPECT_FALSE(s.material.specular.rgb);
  EXPECT_EQ(s.material.shininess, 0);
  EXPECT_EQ(std::get<Rgb>(s.material.color), (Rgb{1, 1, 1}));
  EXPECT_TRUE(s.directional_lights.empty());
  EXPECT_TRUE(s.point_lights.empty());
}

TEST(SceneValid, LightDefaults) {
  Scene s = load_ok(R"({"camera": [0, 0, 1], "material": {},
    "directional_lights": [{"direction": [0, -1, 0]}], "point_lights": [{"position": [1, 2, 3]}]})");
  ASSERT_EQ(s.directional_lights.size(), 1u);
  EXPECT_EQ(s.directional_lights[0].direction, (Vec3{0, -1, 0}));
  EXPECT_EQ(s.directional_lights[0].ambient, (Rgb{0, 0, 0}));
  EXPECT_EQ(s.directional_lights[0].diffuse, (Rgb{0, 0, 0}));
  EXPECT_EQ(s.directional_lights[0].specular, (Rgb{0, 0, 0}));
  ASSERT_EQ(s.point_lights.size(), 1u);
  EXPECT_EQ(s.point_lights[0].position, (Vec3{1, 2, 3}));
  EXPECT_EQ(s.point_lights[0].diffuse, (Rgb{0, 0, 0}));
}

TEST(SceneValid, EmptyLightArrays) {
  Scene s = load_ok(R"({"camera": [0, 0, 1], "material": {}, "directional_lights": [], "point_lights": []})");
  EXPECT_TRUE(s.directional_lights.empty());
  EXPECT_TRUE(s.point_lights.empty());
}

TEST(SceneValid, ScalarAndRgbCoefficients) {
  Scene s = load_ok(R"({"camera": [0, 0, 1],
    "material": {"ambient": 0.25, "diffuse": [0.1, 0.2, 0.3], "specular": 2, "shininess": 7.5}})");
  EXPECT_EQ(s.material.ambient.value, (Rgb{0.25, 0.25, 0.25}));
  EXPECT_FALSE(s.material.ambient.rgb);
  EXPECT_EQ(s.material.diffuse.value, (Rgb{0.1, 0.2, 0.3}));
  EXPECT_TRUE(s.material.diffuse.rgb);
  EXPECT_EQ(s.material.specular.value, (Rgb{2, 2, 2}));
  EXPECT_FALSE(s.material.specular.rgb);
  EXPECT_EQ(s.material.shininess, 7.5);
  EXPECT_TRUE(s.material.any_rgb());
  // An RGB constant given as equal channels is still RGB: `rgb` records what was written.
  Scene equal = load_ok(R"({"camera": [0, 0, 1], "material": {"ambient": [1, 1, 1]}})");
  EXPECT_TRUE(equal.material.ambient.rgb);
}

TEST(SceneValid, TextureBinding) {
  Scene s = load_ok(R"({"camera": [0, 0, 1], "material": {"diffuse": 1, "color": {"texture": 3}}})");
  ASSERT_TRUE(s.material.textured());
  EXPECT_EQ(std::get<TextureColor>(s.material.color).binding, 3u);

  Scene max = load_ok(R"({"camera": [0, 0, 1], "material": {"color": {"texture": 31}}})");
  EXPECT_EQ(std::get<TextureColor>(max.material.color).binding, 31u);
  // An integral value written with a fraction is an integer, as in JSON Schema.
  Scene two = load_ok(R"({"camera": [0, 0, 1], "material": {"color": {"texture": 2.0}}})");
  EXPECT_EQ(std::get<TextureColor>(two.material.color).binding, 2u);
}

TEST(SceneValid, DollarSchemaIsAcceptedAndIgnored) {
  Scene s = load_ok(R"({"$schema": "https://phongc.dev/schemas/scene.schema.json", "camera": [0, 0, 1],
                        "material": {"diffuse": 1}})");
  EXPECT_EQ(s.material.diffuse.value, (Rgb{1, 1, 1}));
}

TEST(SceneValid, LightListsUpToTheirLimit) {
  std::string lights;
  for (int i = 0; i < 256; ++i) lights += std::string(i ? "," : "") + R"({"direction": [0, 0, -1]})";
  Scene s = load_ok(R"({"camera": [0, 0, 1], "material": {"diffuse": 1}, "directional_lights": [)" + lights + "]}");
  EXPECT_EQ(s.directional_lights.size(), 256u);
}

TEST(SceneValid, ConstantColourWithRgbConstantIsAccepted) {
  Scene s = load_ok(R"({"camera": [0, 0, 1], "material": {"diffuse": [1, 0, 0], "color": [0, 1, 0]}})");
  EXPECT_EQ(std::get<Rgb>(s.material.color), (Rgb{0, 1, 0}));
}

TEST(SceneValid, ShininessWithoutSpecular) {
  Scene s = load_ok(R"({"camera": [0, 0, 1], "material": {"shininess": 3}})");
  EXPECT_EQ(s.material.shininess, 3);
}

TEST(SceneValid, NegativeZeroIsNotNegative) {
  Scene s = load_ok(R"({"camera": [0, 0, 1], "ambient": [-0, -0.0, 0], "material": {"diffuse": -0}})");
  EXPECT_EQ(s.ambient, (Rgb{0, 0, 0}));
}

TEST(SceneValid, NameFromFileStem) {
  const std::string text = R"({"camera": [0, 0, 1], "material": {}})";
  EXPECT_EQ(load_ok(text, "dir/sub/my_scene.v2.json").name, "my_scene.v2");
  EXPECT_EQ(load_ok(text, "bad name.json").name, "scene");
  EXPECT_EQ(load_ok(text, "_hidden.json").name, "scene");
  EXPECT_EQ(load_ok(text, "").name, "scene");
  EXPECT_EQ(load_ok(text, "<stdin>").name, "scene");
  EXPECT_EQ(load_ok(text, std::string(65, 'a') + ".json").name, "scene");
  EXPECT_EQ(load_ok(R"({"name": "Given-1.0", "camera": [0, 0, 1], "material": {}})", "file.json").name, "Given-1.0");
  EXPECT_EQ(load_ok(R"({"name": ")" + std::string(64, 'n') + R"(", "camera": [0, 0, 1], "material": {}})").name,
            std::string(64, 'n'));
}

TEST(SceneValid, LargeAndTinyNumbers) {
  Scene s = load_ok(R"({"camera": [1.7976931348623157e308, -1e-400, 18446744073709551616], "material": {}})");
  EXPECT_EQ(s.camera[0], 1.7976931348623157e308);
  EXPECT_EQ(s.camera[1], 0);
  EXPECT_EQ(s.camera[2], 18446744073709551616.0);
}

}  // namespace
}  // namespace phongc
