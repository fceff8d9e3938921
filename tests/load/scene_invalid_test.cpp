// One test (at least) per rule of the scene format, each checking the whole
// formatted diagnostic: position, pointer and wording.
#include <gtest/gtest.h>

#include <filesystem>

#include "load/load.h"

namespace phongc {
namespace {

std::string errors(std::string_view text) {
  Result<Scene> scene = load_scene(text, "s.json");
  return scene.ok() ? "<loaded>" : format(scene.errors());
}

// `material` spliced into a scene that is otherwise valid; the material's
// opening brace is on line 2, column 15.
std::string with_material(std::string_view material) {
  return std::string("{\"camera\": [0, 0, 1],\n  \"material\": ") + std::string(material) + "}";
}

TEST(SceneInvalid, RootMustBeAnObject) {
  EXPECT_EQ(errors(" [1, 2]"),
            "s.json:1:2: error: (root): expected a scene object, got an array of 2 elements [P1101]\n");
  EXPECT_EQ(errors("null"), "s.json:1:1: error: (root): expected a scene object, got null [P1101]\n");
}

TEST(SceneInvalid, MissingRequiredKeysAtTheOpeningBrace) {
  EXPECT_EQ(errors("\n  {}"),
            "s.json:2:3: error: (root): missing required key 'camera' [P1103]\n"
            "s.json:2:3: error: (root): missing required key 'material' [P1103]\n");
}

TEST(SceneInvalid, UnknownKeySuggestsTheClosest) {
  EXPECT_EQ(errors(with_material(R"({"colour": [1, 1, 1]})")),
            "s.json:2:16: error: /material/colour: unknown key 'colour'; did you mean 'color'? "
            "allowed keys: ambient, color, diffuse, shininess, specular [P1102]\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {}, "pointlights": []})"),
            "s.json:1:39: error: /pointlights: unknown key 'pointlights'; did you mean 'point_lights'? "
            "allowed keys: $schema, ambient, camera, directional_lights, material, name, point_lights, precision, "
            "runtime, tolerance [P1102]\n");
  // A swap of two letters is one edit.
  EXPECT_EQ(errors(with_material(R"({"ambeint": 1})")),
            "s.json:2:16: error: /material/ambeint: unknown key 'ambeint'; did you mean 'ambient'? "
            "allowed keys: ambient, color, diffuse, shininess, specular [P1102]\n");
}

TEST(SceneInvalid, UnknownKeyWithoutSuggestion) {
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {}, "lights": []})"),
            "s.json:1:39: error: /lights: unknown key 'lights'; "
            "allowed keys: $schema, ambient, camera, directional_lights, material, name, point_lights, precision, "
            "runtime, tolerance [P1102]\n");
}

TEST(SceneInvalid, UnknownKeyPointerIsEscapedAndPrintable) {
  EXPECT_EQ(errors(with_material(R"({"a/b~c\n": 1})")),
            "s.json:2:16: error: /material/a~1b~0c\\n: unknown key 'a/b~c\\n'; "
            "allowed keys: ambient, color, diffuse, shininess, specular [P1102]\n");
}

TEST(SceneInvalid, Name) {
  EXPECT_EQ(errors(R"({"name": "my scene", "camera": [0, 0, 1], "material": {}})"),
            "s.json:1:10: error: /name: 'my scene' is not a valid name; "
            "allowed: 1 to 64 characters matching ^[A-Za-z0-9][A-Za-z0-9_.-]*$ [P1108]\n");
  EXPECT_EQ(errors(R"({"name": "", "camera": [0, 0, 1], "material": {}})"),
            "s.json:1:10: error: /name: '' is not a valid name; "
            "allowed: 1 to 64 characters matching ^[A-Za-z0-9][A-Za-z0-9_.-]*$ [P1108]\n");
  EXPECT_EQ(errors(R"({"name": "../x", "camera": [0, 0, 1], "material": {}})"),
            "s.json:1:10: error: /name: '../x' is not a valid name; "
            "allowed: 1 to 64 characters matching ^[A-Za-z0-9][A-Za-z0-9_.-]*$ [P1108]\n");
  EXPECT_EQ(errors(R"({"name": ")" + std::string(65, 'n') + R"(", "camera": [0, 0, 1], "material": {}})"),
            "s.json:1:10: error: /name: the name has 65 characters; "
            "allowed: 1 to 64 characters matching ^[A-Za-z0-9][A-Za-z0-9_.-]*$ [P1107]\n");
  EXPECT_EQ(errors(R"({"name": 7, "camera": [0, 0, 1], "material": {}})"),
            "s.json:1:10: error: /name: expected a string, got a number [P1101]\n");
}

TEST(SceneInvalid, VectorWrongType) {
  EXPECT_EQ(errors(R"({"camera": "up", "material": {}})"),
            "s.json:1:12: error: /camera: expected an array of 3 numbers [x, y, z], got a string [P1101]\n");
  EXPECT_EQ(errors(R"({"ambient": {"r": 1}, "camera": [0, 0, 1], "material": {}})"),
            "s.json:1:13: error: /ambient: expected an array of 3 numbers [r, g, b], got an object [P1101]\n");
}

TEST(SceneInvalid, VectorWrongLength) {
  EXPECT_EQ(
      errors(R"({"camera": [0, 1], "material": {}})"),
      "s.json:1:12: error: /camera: expected an array of 3 numbers [x, y, z], got an array of 2 elements [P1101]\n");
  EXPECT_EQ(errors(R"({"camera": [], "material": {}})"),
            "s.json:1:12: error: /camera: expected an array of 3 numbers [x, y, z], got an empty array [P1101]\n");
  EXPECT_EQ(
      errors(R"({"camera": [0, 1, 2, 3], "material": {}})"),
      "s.json:1:12: error: /camera: expected an array of 3 numbers [x, y, z], got an array of 4 elements [P1101]\n");
}

TEST(SceneInvalid, VectorElementWrongType) {
  EXPECT_EQ(errors(R"({"camera": [0, "1", null], "material": {}})"),
            "s.json:1:16: error: /camera/1: expected a number, got a string [P1101]\n"
            "s.json:1:21: error: /camera/2: expected a number, got null [P1101]\n");
  EXPECT_EQ(errors(R"({"ambient": [0, true, 0], "camera": [0, 0, 1], "material": {}})"),
            "s.json:1:17: error: /ambient/1: expected a number >= 0, got a boolean [P1101]\n");
}

TEST(SceneInvalid, NegativeColour) {
  EXPECT_EQ(errors(R"({"ambient": [0, -0.5, 0], "camera": [0, 0, 1], "material": {}})"),
            "s.json:1:17: error: /ambient/1: -0.5 is negative; allowed: a number >= 0 [P1104]\n");
}

TEST(SceneInvalid, NumberOutOfDoubleRange) {
  EXPECT_EQ(errors(R"({"camera": [0, -1e400, 0], "material": {}})"),
            "s.json:1:16: error: /camera/1: -1e400 is out of range; "
            "allowed: a number with magnitude <= 1.7976931348623157e+308 [P1007]\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {"shininess": 2e308}})"),
            "s.json:1:49: error: /material/shininess: 2e308 is out of range; "
            "allowed: a number with magnitude <= 1.7976931348623157e+308 [P1007]\n");
}

TEST(SceneInvalid, MaterialWrongType) {
  EXPECT_EQ(errors(with_material("[]")),
            "s.json:2:15: error: /material: expected a material object, got an empty array [P1101]\n");
}

TEST(SceneInvalid, CoefficientWrongType) {
  EXPECT_EQ(errors(with_material(R"({"diffuse": "much"})")),
            "s.json:2:27: error: /material/diffuse: expected a number >= 0 or an array of 3 numbers [r, g, b], "
            "got a string [P1101]\n");
}

TEST(SceneInvalid, CoefficientNegative) {
  EXPECT_EQ(errors(with_material(R"({"ambient": -2, "diffuse": [1, -1e-3, 0]})")),
            "s.json:2:27: error: /material/ambient: -2 is negative; allowed: a number >= 0 [P1104]\n"
            "s.json:2:46: error: /material/diffuse/1: -0.001 is negative; allowed: a number >= 0 [P1104]\n");
  EXPECT_EQ(errors(with_material(R"({"specular": [1, 1, 1, 1], "shininess": 1})")),
            "s.json:2:28: error: /material/specular: expected an array of 3 numbers [r, g, b], "
            "got an array of 4 elements [P1101]\n");
}

TEST(SceneInvalid, Shininess) {
  EXPECT_EQ(errors("{\"camera\": [0, 0, 1],\n  \"material\": {\"shininess\": -1}}"),
            "s.json:2:29: error: /material/shininess: -1 is negative; allowed: a number >= 0 [P1104]\n");
  EXPECT_EQ(errors(with_material(R"({"shininess": "high"})")),
            "s.json:2:29: error: /material/shininess: expected a number >= 0, got a string [P1101]\n");
}

TEST(SceneInvalid, ShininessRequiredWithSpecular) {
  EXPECT_EQ(errors(with_material(R"({"specular": 0.5})")),
            "s.json:2:15: error: /material: 'shininess' is required when 'specular' is given [P1112]\n");
}

TEST(SceneInvalid, ColourWrongType) {
  EXPECT_EQ(errors(with_material(R"({"color": "red"})")),
            "s.json:2:25: error: /material/color: expected an array of 3 numbers [r, g, b] or an object "
            "{\"texture\": binding}, got a string [P1101]\n");
  EXPECT_EQ(errors(with_material(R"({"color": [1, -1, 1]})")),
            "s.json:2:29: error: /material/color/1: -1 is negative; allowed: a number >= 0 [P1104]\n");
}

TEST(SceneInvalid, TextureObject) {
  EXPECT_EQ(errors(with_material(R"({"color": {}})")),
            "s.json:2:25: error: /material/color: missing required key 'texture' [P1103]\n");
  EXPECT_EQ(errors(with_material(R"({"color": {"texture": 0, "textures": 1}})")),
            "s.json:2:40: error: /material/color/textures: unknown key 'textures'; did you mean 'texture'? "
            "allowed keys: texture [P1102]\n");
}

TEST(SceneInvalid, TextureBinding) {
  EXPECT_EQ(errors(with_material(R"({"color": {"texture": "t0"}})")),
            "s.json:2:37: error: /material/color/texture: expected an integer 0..31, got a string [P1101]\n");
  EXPECT_EQ(errors(with_material(R"({"color": {"texture": 1.5}})")),
            "s.json:2:37: error: /material/color/texture: 1.5 is not an integer; allowed: an integer 0..31 [P1109]\n");
  EXPECT_EQ(errors(with_material(R"({"color": {"texture": -1}})")),
            "s.json:2:37: error: /material/color/texture: -1 is out of range; allowed: an integer 0..31 [P1110]\n");
  EXPECT_EQ(errors(with_material(R"({"color": {"texture": 32}})")),
            "s.json:2:37: error: /material/color/texture: 32 is out of range; allowed: an integer 0..31 [P1110]\n");
  EXPECT_EQ(errors(with_material(R"({"color": {"texture": 4294967296}})")),
            "s.json:2:37: error: /material/color/texture: 4294967296 is out of range; "
            "allowed: an integer 0..31 [P1110]\n");
}

TEST(SceneInvalid, TextureBindingOfTheValuesBlockWithRunTimeValues) {
  // Binding 2 is free when every value is baked in, taken by the block otherwise.
  EXPECT_EQ(errors(with_material(R"({"diffuse": 1, "color": {"texture": 2}})")), "<loaded>");
  EXPECT_EQ(errors(R"({"runtime": true, "camera": [0, 0, 1],
  "material": {"diffuse": 1, "color": {"texture": 2}}})"),
            "s.json:2:51: error: /material/color/texture: binding 2 is taken by the run-time values block "
            "(set 0, binding 2); allowed: another binding 0..31 [P1114]\n");
  EXPECT_NE(errors(R"({"camera": [0, 0, 1], "point_lights": {"count": 1},
  "material": {"diffuse": 1, "color": {"texture": 2}}})")
                .find("error: /material/color/texture: binding 2 is taken"),
            std::string::npos);
}

TEST(SceneInvalid, TooManyLightsInAList) {
  std::string lights;
  for (int i = 0; i < 257; ++i) lights += std::string(i ? "," : "") + R"({"position": [0, 0, 1]})";
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {"diffuse": 1}, "point_lights": [)" + lights + "]}"),
            "s.json:1:67: error: /point_lights: 257 lights; allowed: at most 256 in one list [P1122]\n");
  EXPECT_EQ(
      errors(R"({"camera": [0, 0, 1], "material": {"diffuse": 1}, "point_lights": {"values": [)" + lights + "]}}"),
      "s.json:1:78: error: /point_lights/values: 257 lights; allowed: at most 256 in one list [P1122]\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {"diffuse": 1}, "point_lights": {"count": 257}})"),
            "s.json:1:77: error: /point_lights/count: 257 is out of range; allowed: an integer 0..256 [P1110]\n");
}

TEST(SceneInvalid, ShininessBeyondTheTier) {
  EXPECT_EQ(errors(with_material(R"({"specular": 1, "shininess": 3.5e38})")),
            "s.json:2:44: error: /material/shininess: shininess 3.5e+38 does not fit in fp32; "
            "allowed: at most 3.4028234663852886e+38 [P1124]\n");
  EXPECT_EQ(errors(R"({"precision": "fp16", "camera": [0, 0, 1], "material": {"specular": 1, "shininess": 70000}})"),
            "s.json:1:85: error: /material/shininess: shininess 70000 does not fit in fp16; "
            "allowed: at most 65504 [P1124]\n");
}

TEST(SceneInvalid, DollarSchemaMustBeAString) {
  EXPECT_EQ(errors(R"({"$schema": 1, "camera": [0, 0, 1], "material": {}})"),
            "s.json:1:13: error: /$schema: expected a string (the schema's URI), got a number [P1101]\n");
}

TEST(SceneInvalid, NulByteIsAnErrorWhereItStands) {
  // nlohmann's lexer would end the input at the NUL and drop what follows.
  const std::string scene = R"({"camera": [0, 0, 1], "material": {}})";
  EXPECT_EQ(errors(scene + std::string("\0garbage", 8)),
            "s.json:1:38: error: a NUL byte; allowed: JSON text, "
            "which never contains one [P1004]\n");
  std::string inside = scene;
  inside.insert(20, std::string("}\0", 2));
  EXPECT_EQ(errors(inside), "s.json:1:22: error: a NUL byte; allowed: JSON text, which never contains one [P1004]\n");
}

TEST(SceneInvalid, AnythingAfterTheValueIsAnError) {
  EXPECT_NE(errors(R"({"camera": [0, 0, 1], "material": {}} {})").find("s.json:1:39: error: invalid JSON"),
            std::string::npos);
}

TEST(SceneInvalid, FilesAreReadWithACap) {
  // An endless device file is refused after the cap, not read forever.
  auto endless = load_scene_file("/dev/zero");
  ASSERT_FALSE(endless.ok());
  EXPECT_EQ(format(endless.errors()),
            "/dev/zero: error: the file is larger than 1048576 bytes; allowed: at most 1048576 bytes [P1002]\n");
}

TEST(SceneInvalid, TextureNeedsScalarConstants) {
  EXPECT_EQ(errors(with_material(R"({"diffuse": [1, 1, 1], "color": {"texture": 0}})")),
            "s.json:2:47: error: /material/color: a texture colour is only used with scalar ambient, diffuse and "
            "specular; here 'diffuse' is RGB [P1113]\n");
  EXPECT_EQ(errors(with_material(R"({"color": {"texture": 0}, "ambient": [1, 1, 1], "specular": [1, 1, 1], )"
                                 R"("shininess": 1})")),
            "s.json:2:25: error: /material/color: a texture colour is only used with scalar ambient, diffuse and "
            "specular; here 'ambient' and 'specular' are RGB [P1113]\n");
}

TEST(SceneInvalid, DirectionalLights) {
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {}, "directional_lights": {}})"),
            "s.json:1:61: error: /directional_lights: a light list object needs 'count', 'values' or both [P1120]\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {}, "directional_lights": [1]})"),
            "s.json:1:62: error: /directional_lights/0: expected a directional light object, got a number [P1101]\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {}, "directional_lights": [{"diffuse": [1, 1, 1]}]})"),
            "s.json:1:62: error: /directional_lights/0: missing required key 'direction' [P1103]\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {}, "directional_lights": [{"direction": [0, -0.0, 0]}]})"),
            "s.json:1:76: error: /directional_lights/0/direction: the direction must not be the zero vector [P1111]\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {},
  "directional_lights": [{"direction": [0, 0, -1]}, {"direction": [1, 0, 0], "difuse": [1, 1, 1]}]})"),
            "s.json:2:78: error: /directional_lights/1/difuse: unknown key 'difuse'; did you mean 'diffuse'? "
            "allowed keys: ambient, diffuse, direction, specular [P1102]\n");
}

TEST(SceneInvalid, PointLights) {
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {}, "point_lights": "none"})"),
            "s.json:1:55: error: /point_lights: expected an array of point lights, got a string [P1101]\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {}, "point_lights": [{}, []]})"),
            "s.json:1:56: error: /point_lights/0: missing required key 'position' [P1103]\n"
            "s.json:1:60: error: /point_lights/1: expected a point light object, got an empty array [P1101]\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {},
  "point_lights": [{"position": [0, 0, 0], "specular": [0, -4, 0]}]})"),
            "s.json:2:60: error: /point_lights/0/specular/1: -4 is negative; allowed: a number >= 0 [P1104]\n");
}

TEST(SceneInvalid, AllErrorsInDocumentOrder) {
  // Found in the loader's order (camera, material, lights), reported in the file's.
  const char* text = R"({
  "point_lights": [{"position": [0, 0], "diffuse": [1, 1, -1]}],
  "material": {"specular": -1, "colr": [1, 1, 1]},
  "name": "a b",
  "ambient": "dark"
})";
  EXPECT_EQ(errors(text),
            "s.json:1:1: error: (root): missing required key 'camera' [P1103]\n"
            "s.json:2:33: error: /point_lights/0/position: expected an array of 3 numbers [x, y, z], "
            "got an array of 2 elements [P1101]\n"
            "s.json:2:59: error: /point_lights/0/diffuse/2: -1 is negative; allowed: a number >= 0 [P1104]\n"
            "s.json:3:15: error: /material: 'shininess' is required when 'specular' is given [P1112]\n"
            "s.json:3:28: error: /material/specular: -1 is negative; allowed: a number >= 0 [P1104]\n"
            "s.json:3:32: error: /material/colr: unknown key 'colr'; did you mean 'color'? "
            "allowed keys: ambient, color, diffuse, shininess, specular [P1102]\n"
            "s.json:4:11: error: /name: 'a b' is not a valid name; "
            "allowed: 1 to 64 characters matching ^[A-Za-z0-9][A-Za-z0-9_.-]*$ [P1108]\n"
            "s.json:5:14: error: /ambient: expected an array of 3 numbers [r, g, b], got a string [P1101]\n");
}

TEST(SceneInvalid, DuplicateKeys) {
  EXPECT_EQ(errors("{\"camera\": [0, 0, 1],\n \"material\": {},\n \"camera\": [0, 0, 2]}"),
            "s.json:3:2: error: /camera: duplicate key 'camera'; each key may appear once [P1005]\n");
  // The duplicate's value is not checked: only the first one counts.
  EXPECT_EQ(errors(with_material(R"({"diffuse": 1, "diffuse": "x"})")),
            "s.json:2:30: error: /material/diffuse: duplicate key 'diffuse'; each key may appear once [P1005]\n");
}

TEST(SceneInvalid, ParseErrorsArePositioned) {
  EXPECT_EQ(errors(""),
            "s.json:1:1: error: invalid JSON: syntax error while parsing value - unexpected end of input; "
            "expected '[', '{', or a literal [P1003]\n");
  EXPECT_EQ(errors("{\"camera\": [0, 0, 1]\n \"material\": {}}"),
            "s.json:2:2: error: invalid JSON: syntax error while parsing object - unexpected string literal; "
            "expected '}' [P1003]\n");
  EXPECT_EQ(errors("{\"camera\": [0, 0, 1,], \"material\": {}}"),
            "s.json:1:21: error: invalid JSON: syntax error while parsing value - unexpected ']'; "
            "expected '[', '{', or a literal [P1003]\n");
  EXPECT_EQ(errors("{\"camera\": [0, 0, tru]}"),
            "s.json:1:22: error: invalid JSON: syntax error while parsing value - invalid literal; "
            "last read: '0, tru]' [P1003]\n");
  EXPECT_EQ(errors("{\"name\": \"abc\n\"}"),
            "s.json:1:14: error: invalid JSON: syntax error while parsing value - invalid string: control character "
            "U+000A (LF) must be escaped to \\u000A or \\n; last read: '\"abc<U+000A>' [P1003]\n");
  EXPECT_EQ(errors("{\"camera\": [0, 0, 1], \"material\": {}} x"),
            "s.json:1:39: error: invalid JSON: syntax error while parsing value - invalid literal; "
            "last read: '\"material\": {}} x'; expected end of input [P1003]\n");
  EXPECT_EQ(errors("{\"camera\": [0, 0, 1], \"material\": {}} {}"),
            "s.json:1:39: error: invalid JSON: syntax error while parsing value - unexpected '{'; "
            "expected end of input [P1003]\n");
  EXPECT_EQ(errors("{\"camera\": [1,,2]}"),
            "s.json:1:15: error: invalid JSON: syntax error while parsing value - unexpected ','; "
            "expected '[', '{', or a literal [P1003]\n");
  EXPECT_EQ(errors("{\"camera\" [0, 0, 1]}"),
            "s.json:1:11: error: invalid JSON: syntax error while parsing object separator - unexpected '['; "
            "expected ':' [P1003]\n");
  EXPECT_EQ(errors("{\"camera\": [0, 0, 1] \"a\\\"b\"}"),
            "s.json:1:22: error: invalid JSON: syntax error while parsing object - unexpected string literal; "
            "expected '}' [P1003]\n");
  EXPECT_EQ(errors("{\"camera\": [0, 0 1e5]}"),
            "s.json:1:18: error: invalid JSON: syntax error while parsing array - unexpected number literal; "
            "expected ']' [P1003]\n");
  EXPECT_EQ(errors("[true false]"),
            "s.json:1:7: error: invalid JSON: syntax error while parsing array - unexpected false literal; "
            "expected ']' [P1003]\n");
  EXPECT_EQ(errors("{\"camera\": [0, 0, 1],\n"),
            "s.json:2:1: error: invalid JSON: syntax error while parsing object key - unexpected end of input; "
            "expected string literal [P1003]\n");
}

TEST(SceneInvalid, ErrorsBeforeASyntaxErrorAreKept) {
  EXPECT_EQ(errors(R"({"a": 1, "a": 2, "b" 3})"),
            "s.json:1:10: error: /a: duplicate key 'a'; each key may appear once [P1005]\n"
            "s.json:1:22: error: invalid JSON: syntax error while parsing object separator - unexpected number "
            "literal; expected ':' [P1003]\n");
}

TEST(SceneInvalid, DeepNesting) {
  std::string deep = "{\"camera\": " + std::string(100, '[') + std::string(100, ']') + ", \"material\": {}}";
  EXPECT_EQ(errors(deep),
            "s.json:1:75: error: /camera/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/"
            "0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0: nesting is too deep; "
            "at most 64 nested arrays and objects are allowed [P1006]\n");
  std::string hostile(200'000, '[');
  EXPECT_NE(errors(hostile).find("nesting is too deep"), std::string::npos);
}

TEST(SceneInvalid, InvalidUtf8) {
  EXPECT_EQ(errors("{\"name\": \"a\xFF\", \"camera\": [0, 0, 1], \"material\": {}}"),
            "s.json:1:12: error: invalid JSON: syntax error while parsing value - invalid string: ill-formed UTF-8 "
            "byte; last read: '\"a\\xFF' [P1003]\n");
  EXPECT_EQ(errors("{\"camera\": [0, 0, 1], \"material\": {}, \xC3\xA9: 1}"),
            "s.json:1:39: error: invalid JSON: syntax error while parsing object key - invalid literal; "
            "last read: '\"material\": {}, \\xC3'; expected string literal [P1003]\n");
}

TEST(SceneInvalid, CrlfLineEnds) {
  EXPECT_EQ(errors("{\r\n  \"camera\": [0, 0, 1],\r\n\r\n  \"material\": {\"shininess\": -1}\r\n}\r\n"),
            "s.json:4:29: error: /material/shininess: -1 is negative; allowed: a number >= 0 [P1104]\n");
  EXPECT_EQ(errors("{\r\n  \"camera\": [0, 0, 1],\r\n  \"material\": {}\r\n  \"x\": 1}"),
            "s.json:4:3: error: invalid JSON: syntax error while parsing object - unexpected string literal; "
            "expected '}' [P1003]\n");
}

TEST(SceneInvalid, UnreadableFile) {
  std::filesystem::path missing = std::filesystem::path(PHONGC_SOURCE_DIR) / "tests/load/data/no-such-file.json";
  Result<Scene> scene = load_scene_file(missing);
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(format(scene.errors()),
            missing.string() + ": error: cannot read the file: No such file or directory [P1001]\n");

  Result<Scene> directory = load_scene_file(PHONGC_SOURCE_DIR);
  ASSERT_FALSE(directory.ok());
  EXPECT_EQ(format(directory.errors()),
            std::string(PHONGC_SOURCE_DIR) + ": error: cannot read the file: Is a directory [P1001]\n");
}

}  // namespace
}  // namespace phongc
