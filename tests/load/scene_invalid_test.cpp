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
  EXPECT_EQ(errors(" [1, 2]"), "s.json:1:2: error P1101: (root): expected a scene object, got an array of 2 elements\n");
  EXPECT_EQ(errors("null"), "s.json:1:1: error P1101: (root): expected a scene object, got null\n");
}

TEST(SceneInvalid, MissingRequiredKeysAtTheOpeningBrace) {
  EXPECT_EQ(errors("\n  {}"),
            "s.json:2:3: error P1103: (root): missing required key 'camera'\n"
            "s.json:2:3: error P1103: (root): missing required key 'material'\n");
}

TEST(SceneInvalid, UnknownKeySuggestsTheClosest) {
  EXPECT_EQ(errors(with_material(R"({"colour": [1, 1, 1]})")),
            "s.json:2:16: error P1102: /material/colour: unknown key 'colour'; did you mean 'color'? "
            "allowed keys: ambient, color, diffuse, shininess, specular\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {}, "pointlights": []})"),
            "s.json:1:39: error P1102: /pointlights: unknown key 'pointlights'; did you mean 'point_lights'? "
            "allowed keys: $schema, ambient, camera, directional_lights, material, name, point_lights, precision, runtime, tolerance\n");
  // A swap of two letters is one edit.
  EXPECT_EQ(errors(with_material(R"({"ambeint": 1})")),
            "s.json:2:16: error P1102: /material/ambeint: unknown key 'ambeint'; did you mean 'ambient'? "
            "allowed keys: ambient, color, diffuse, shininess, specular\n");
}

TEST(SceneInvalid, UnknownKeyWithoutSuggestion) {
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {}, "lights": []})"),
            "s.json:1:39: error P1102: /lights: unknown key 'lights'; "
            "allowed keys: $schema, ambient, camera, directional_lights, material, name, point_lights, precision, runtime, tolerance\n");
}

TEST(SceneInvalid, UnknownKeyPointerIsEscapedAndPrintable) {
  EXPECT_EQ(errors(with_material(R"({"a/b~c\n": 1})")),
            "s.json:2:16: error P1102: /material/a~1b~0c\\n: unknown key 'a/b~c\\n'; "
            "allowed keys: ambient, color, diffuse, shininess, specular\n");
}

TEST(SceneInvalid, Name) {
  EXPECT_EQ(errors(R"({"name": "my scene", "camera": [0, 0, 1], "material": {}})"),
            "s.json:1:10: error P1108: /name: 'my scene' is not a valid name; "
            "allowed: 1 to 64 characters matching ^[A-Za-z0-9][A-Za-z0-9_.-]*$\n");
  EXPECT_EQ(errors(R"({"name": "", "camera": [0, 0, 1], "material": {}})"),
            "s.json:1:10: error P1108: /name: '' is not a valid name; "
            "allowed: 1 to 64 characters matching ^[A-Za-z0-9][A-Za-z0-9_.-]*$\n");
  EXPECT_EQ(errors(R"({"name": "../x", "camera": [0, 0, 1], "material": {}})"),
            "s.json:1:10: error P1108: /name: '../x' is not a valid name; "
            "allowed: 1 to 64 characters matching ^[A-Za-z0-9][A-Za-z0-9_.-]*$\n");
  EXPECT_EQ(errors(R"({"name": ")" + std::string(65, 'n') + R"(", "camera": [0, 0, 1], "material": {}})"),
            "s.json:1:10: error P1107: /name: the name has 65 characters; "
            "allowed: 1 to 64 characters matching ^[A-Za-z0-9][A-Za-z0-9_.-]*$\n");
  EXPECT_EQ(errors(R"({"name": 7, "camera": [0, 0, 1], "material": {}})"),
            "s.json:1:10: error P1101: /name: expected a string, got a number\n");
}

TEST(SceneInvalid, VectorWrongType) {
  EXPECT_EQ(errors(R"({"camera": "up", "material": {}})"),
            "s.json:1:12: error P1101: /camera: expected an array of 3 numbers [x, y, z], got a string\n");
  EXPECT_EQ(errors(R"({"ambient": {"r": 1}, "camera": [0, 0, 1], "material": {}})"),
            "s.json:1:13: error P1101: /ambient: expected an array of 3 numbers [r, g, b], got an object\n");
}

TEST(SceneInvalid, VectorWrongLength) {
  EXPECT_EQ(errors(R"({"camera": [0, 1], "material": {}})"),
            "s.json:1:12: error P1101: /camera: expected an array of 3 numbers [x, y, z], got an array of 2 elements\n");
  EXPECT_EQ(errors(R"({"camera": [], "material": {}})"),
            "s.json:1:12: error P1101: /camera: expected an array of 3 numbers [x, y, z], got an empty array\n");
  EXPECT_EQ(errors(R"({"camera": [0, 1, 2, 3], "material": {}})"),
            "s.json:1:12: error P1101: /camera: expected an array of 3 numbers [x, y, z], got an array of 4 elements\n");
}

TEST(SceneInvalid, VectorElementWrongType) {
  EXPECT_EQ(errors(R"({"camera": [0, "1", null], "material": {}})"),
            "s.json:1:16: error P1101: /camera/1: expected a number, got a string\n"
            "s.json:1:21: error P1101: /camera/2: expected a number, got null\n");
  EXPECT_EQ(errors(R"({"ambient": [0, true, 0], "camera": [0, 0, 1], "material": {}})"),
            "s.json:1:17: error P1101: /ambient/1: expected a number >= 0, got a boolean\n");
}

TEST(SceneInvalid, NegativeColour) {
  EXPECT_EQ(errors(R"({"ambient": [0, -0.5, 0], "camera": [0, 0, 1], "material": {}})"),
            "s.json:1:17: error P1104: /ambient/1: -0.5 is negative; allowed: a number >= 0\n");
}

TEST(SceneInvalid, NumberOutOfDoubleRange) {
  EXPECT_EQ(errors(R"({"camera": [0, -1e400, 0], "material": {}})"),
            "s.json:1:16: error P1007: /camera/1: -1e400 is out of range; "
            "allowed: a number with magnitude <= 1.7976931348623157e+308\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {"shininess": 2e308}})"),
            "s.json:1:49: error P1007: /material/shininess: 2e308 is out of range; "
            "allowed: a number with magnitude <= 1.7976931348623157e+308\n");
}

TEST(SceneInvalid, MaterialWrongType) {
  EXPECT_EQ(errors(with_material("[]")), "s.json:2:15: error P1101: /material: expected a material object, got an empty array\n");
}

TEST(SceneInvalid, CoefficientWrongType) {
  EXPECT_EQ(errors(with_material(R"({"diffuse": "much"})")),
            "s.json:2:27: error P1101: /material/diffuse: expected a number >= 0 or an array of 3 numbers [r, g, b], "
            "got a string\n");
}

TEST(SceneInvalid, CoefficientNegative) {
  EXPECT_EQ(errors(with_material(R"({"ambient": -2, "diffuse": [1, -1e-3, 0]})")),
            "s.json:2:27: error P1104: /material/ambient: -2 is negative; allowed: a number >= 0\n"
            "s.json:2:46: error P1104: /material/diffuse/1: -0.001 is negative; allowed: a number >= 0\n");
  EXPECT_EQ(errors(with_material(R"({"specular": [1, 1, 1, 1], "shininess": 1})")),
            "s.json:2:28: error P1101: /material/specular: expected an array of 3 numbers [r, g, b], "
            "got an array of 4 elements\n");
}

TEST(SceneInvalid, Shininess) {
  EXPECT_EQ(errors("{\"camera\": [0, 0, 1],\n  \"material\": {\"shininess\": -1}}"),
            "s.json:2:29: error P1104: /material/shininess: -1 is negative; allowed: a number >= 0\n");
  EXPECT_EQ(errors(with_material(R"({"shininess": "high"})")),
            "s.json:2:29: error P1101: /material/shininess: expected a number >= 0, got a string\n");
}

TEST(SceneInvalid, ShininessRequiredWithSpecular) {
  EXPECT_EQ(errors(with_material(R"({"specular": 0.5})")),
            "s.json:2:15: error P1112: /material: 'shininess' is required when 'specular' is given\n");
}

TEST(SceneInvalid, ColourWrongType) {
  EXPECT_EQ(errors(with_material(R"({"color": "red"})")),
            "s.json:2:25: error P1101: /material/color: expected an array of 3 numbers [r, g, b] or an object "
            "{\"texture\": binding}, got a string\n");
  EXPECT_EQ(errors(with_material(R"({"color": [1, -1, 1]})")),
            "s.json:2:29: error P1104: /material/color/1: -1 is negative; allowed: a number >= 0\n");
}

TEST(SceneInvalid, TextureObject) {
  EXPECT_EQ(errors(with_material(R"({"color": {}})")),
            "s.json:2:25: error P1103: /material/color: missing required key 'texture'\n");
  EXPECT_EQ(errors(with_material(R"({"color": {"texture": 0, "textures": 1}})")),
            "s.json:2:40: error P1102: /material/color/textures: unknown key 'textures'; did you mean 'texture'? "
            "allowed keys: texture\n");
}

TEST(SceneInvalid, TextureBinding) {
  EXPECT_EQ(errors(with_material(R"({"color": {"texture": "t0"}})")),
            "s.json:2:37: error P1101: /material/color/texture: expected an integer 0..31, got a string\n");
  EXPECT_EQ(errors(with_material(R"({"color": {"texture": 1.5}})")),
            "s.json:2:37: error P1109: /material/color/texture: 1.5 is not an integer; allowed: an integer 0..31\n");
  EXPECT_EQ(errors(with_material(R"({"color": {"texture": -1}})")),
            "s.json:2:37: error P1110: /material/color/texture: -1 is out of range; allowed: an integer 0..31\n");
  EXPECT_EQ(errors(with_material(R"({"color": {"texture": 32}})")),
            "s.json:2:37: error P1110: /material/color/texture: 32 is out of range; allowed: an integer 0..31\n");
  EXPECT_EQ(errors(with_material(R"({"color": {"texture": 4294967296}})")),
            "s.json:2:37: error P1110: /material/color/texture: 4294967296 is out of range; "
            "allowed: an integer 0..31\n");
}

TEST(SceneInvalid, TextureBindingOfTheValuesBlockWithRunTimeValues) {
  // Binding 2 is free when every value is baked in, taken by the block otherwise.
  EXPECT_EQ(errors(with_material(R"({"diffuse": 1, "color": {"texture": 2}})")), "<loaded>");
  EXPECT_EQ(errors(R"({"runtime": true, "camera": [0, 0, 1],
  "material": {"diffuse": 1, "color": {"texture": 2}}})"),
            "s.json:2:51: error P1114: /material/color/texture: binding 2 is taken by the run-time values block "
            "(set 0, binding 2); allowed: another binding 0..31\n");
  EXPECT_NE(errors(R"({"camera": [0, 0, 1], "point_lights": {"count": 1},
  "material": {"diffuse": 1, "color": {"texture": 2}}})")
                .find("error P1114"),
            std::string::npos);
}

TEST(SceneInvalid, TooManyLightsInAList) {
  std::string lights;
  for (int i = 0; i < 257; ++i) lights += std::string(i ? "," : "") + R"({"position": [0, 0, 1]})";
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {"diffuse": 1}, "point_lights": [)" + lights + "]}"),
            "s.json:1:67: error P1122: /point_lights: 257 lights; allowed: at most 256 in one list\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {"diffuse": 1}, "point_lights": {"values": [)" + lights +
                   "]}}"),
            "s.json:1:78: error P1122: /point_lights/values: 257 lights; allowed: at most 256 in one list\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {"diffuse": 1}, "point_lights": {"count": 257}})"),
            "s.json:1:77: error P1110: /point_lights/count: 257 is out of range; allowed: an integer 0..256\n");
}

TEST(SceneInvalid, ShininessBeyondTheTier) {
  EXPECT_EQ(errors(with_material(R"({"specular": 1, "shininess": 3.5e38})")),
            "s.json:2:44: error P1124: /material/shininess: shininess 3.5e+38 does not fit in fp32; "
            "allowed: at most 3.4028234663852886e+38\n");
  EXPECT_EQ(errors(R"({"precision": "fp16", "camera": [0, 0, 1], "material": {"specular": 1, "shininess": 70000}})"),
            "s.json:1:85: error P1124: /material/shininess: shininess 70000 does not fit in fp16; "
            "allowed: at most 65504\n");
}

TEST(SceneInvalid, DollarSchemaMustBeAString) {
  EXPECT_EQ(errors(R"({"$schema": 1, "camera": [0, 0, 1], "material": {}})"),
            "s.json:1:13: error P1101: /$schema: expected a string (the schema's URI), got a number\n");
}

TEST(SceneInvalid, NulByteIsAnErrorWhereItStands) {
  // nlohmann's lexer would end the input at the NUL and drop what follows.
  const std::string scene = R"({"camera": [0, 0, 1], "material": {}})";
  EXPECT_EQ(errors(scene + std::string("\0garbage", 8)), "s.json:1:38: error P1004: a NUL byte; allowed: JSON text, "
                                                          "which never contains one\n");
  std::string inside = scene;
  inside.insert(20, std::string("}\0", 2));
  EXPECT_EQ(errors(inside), "s.json:1:22: error P1004: a NUL byte; allowed: JSON text, which never contains one\n");
}

TEST(SceneInvalid, AnythingAfterTheValueIsAnError) {
  EXPECT_NE(errors(R"({"camera": [0, 0, 1], "material": {}} {})").find("s.json:1:39: error P1003: invalid JSON"),
            std::string::npos);
}

TEST(SceneInvalid, FilesAreReadWithACap) {
  // An endless device file is refused after the cap, not read forever.
  auto endless = load_scene_file("/dev/zero");
  ASSERT_FALSE(endless.ok());
  EXPECT_EQ(format(endless.errors()),
            "/dev/zero: error P1002: the file is larger than 1048576 bytes; allowed: at most 1048576 bytes\n");
}

TEST(SceneInvalid, TextureNeedsScalarConstants) {
  EXPECT_EQ(errors(with_material(R"({"diffuse": [1, 1, 1], "color": {"texture": 0}})")),
            "s.json:2:47: error P1113: /material/color: a texture colour is only used with scalar ambient, diffuse and "
            "specular; here 'diffuse' is RGB\n");
  EXPECT_EQ(errors(with_material(R"({"color": {"texture": 0}, "ambient": [1, 1, 1], "specular": [1, 1, 1], )"
                                 R"("shininess": 1})")),
            "s.json:2:25: error P1113: /material/color: a texture colour is only used with scalar ambient, diffuse and "
            "specular; here 'ambient' and 'specular' are RGB\n");
}

TEST(SceneInvalid, DirectionalLights) {
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {}, "directional_lights": {}})"),
            "s.json:1:61: error P1120: /directional_lights: a light list object needs 'count', 'values' or both\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {}, "directional_lights": [1]})"),
            "s.json:1:62: error P1101: /directional_lights/0: expected a directional light object, got a number\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {}, "directional_lights": [{"diffuse": [1, 1, 1]}]})"),
            "s.json:1:62: error P1103: /directional_lights/0: missing required key 'direction'\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {}, "directional_lights": [{"direction": [0, -0.0, 0]}]})"),
            "s.json:1:76: error P1111: /directional_lights/0/direction: the direction must not be the zero vector\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {},
  "directional_lights": [{"direction": [0, 0, -1]}, {"direction": [1, 0, 0], "difuse": [1, 1, 1]}]})"),
            "s.json:2:78: error P1102: /directional_lights/1/difuse: unknown key 'difuse'; did you mean 'diffuse'? "
            "allowed keys: ambient, diffuse, direction, specular\n");
}

TEST(SceneInvalid, PointLights) {
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {}, "point_lights": "none"})"),
            "s.json:1:55: error P1101: /point_lights: expected an array of point lights, got a string\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {}, "point_lights": [{}, []]})"),
            "s.json:1:56: error P1103: /point_lights/0: missing required key 'position'\n"
            "s.json:1:60: error P1101: /point_lights/1: expected a point light object, got an empty array\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1], "material": {},
  "point_lights": [{"position": [0, 0, 0], "specular": [0, -4, 0]}]})"),
            "s.json:2:60: error P1104: /point_lights/0/specular/1: -4 is negative; allowed: a number >= 0\n");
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
            "s.json:1:1: error P1103: (root): missing required key 'camera'\n"
            "s.json:2:33: error P1101: /point_lights/0/position: expected an array of 3 numbers [x, y, z], "
            "got an array of 2 elements\n"
            "s.json:2:59: error P1104: /point_lights/0/diffuse/2: -1 is negative; allowed: a number >= 0\n"
            "s.json:3:15: error P1112: /material: 'shininess' is required when 'specular' is given\n"
            "s.json:3:28: error P1104: /material/specular: -1 is negative; allowed: a number >= 0\n"
            "s.json:3:32: error P1102: /material/colr: unknown key 'colr'; did you mean 'color'? "
            "allowed keys: ambient, color, diffuse, shininess, specular\n"
            "s.json:4:11: error P1108: /name: 'a b' is not a valid name; "
            "allowed: 1 to 64 characters matching ^[A-Za-z0-9][A-Za-z0-9_.-]*$\n"
            "s.json:5:14: error P1101: /ambient: expected an array of 3 numbers [r, g, b], got a string\n");
}

TEST(SceneInvalid, DuplicateKeys) {
  EXPECT_EQ(errors("{\"camera\": [0, 0, 1],\n \"material\": {},\n \"camera\": [0, 0, 2]}"),
            "s.json:3:2: error P1005: /camera: duplicate key 'camera'; each key may appear once\n");
  // The duplicate's value is not checked: only the first one counts.
  EXPECT_EQ(errors(with_material(R"({"diffuse": 1, "diffuse": "x"})")),
            "s.json:2:30: error P1005: /material/diffuse: duplicate key 'diffuse'; each key may appear once\n");
}

TEST(SceneInvalid, ParseErrorsArePositioned) {
  EXPECT_EQ(errors(""),
            "s.json:1:1: error P1003: invalid JSON: syntax error while parsing value - unexpected end of input; "
            "expected '[', '{', or a literal\n");
  EXPECT_EQ(errors("{\"camera\": [0, 0, 1]\n \"material\": {}}"),
            "s.json:2:2: error P1003: invalid JSON: syntax error while parsing object - unexpected string literal; "
            "expected '}'\n");
  EXPECT_EQ(errors("{\"camera\": [0, 0, 1,], \"material\": {}}"),
            "s.json:1:21: error P1003: invalid JSON: syntax error while parsing value - unexpected ']'; "
            "expected '[', '{', or a literal\n");
  EXPECT_EQ(errors("{\"camera\": [0, 0, tru]}"),
            "s.json:1:22: error P1003: invalid JSON: syntax error while parsing value - invalid literal; "
            "last read: '0, tru]'\n");
  EXPECT_EQ(errors("{\"name\": \"abc\n\"}"),
            "s.json:1:14: error P1003: invalid JSON: syntax error while parsing value - invalid string: control character "
            "U+000A (LF) must be escaped to \\u000A or \\n; last read: '\"abc<U+000A>'\n");
  EXPECT_EQ(errors("{\"camera\": [0, 0, 1], \"material\": {}} x"),
            "s.json:1:39: error P1003: invalid JSON: syntax error while parsing value - invalid literal; "
            "last read: '\"material\": {}} x'; expected end of input\n");
  EXPECT_EQ(errors("{\"camera\": [0, 0, 1], \"material\": {}} {}"),
            "s.json:1:39: error P1003: invalid JSON: syntax error while parsing value - unexpected '{'; "
            "expected end of input\n");
  EXPECT_EQ(errors("{\"camera\": [1,,2]}"),
            "s.json:1:15: error P1003: invalid JSON: syntax error while parsing value - unexpected ','; "
            "expected '[', '{', or a literal\n");
  EXPECT_EQ(errors("{\"camera\" [0, 0, 1]}"),
            "s.json:1:11: error P1003: invalid JSON: syntax error while parsing object separator - unexpected '['; "
            "expected ':'\n");
  EXPECT_EQ(errors("{\"camera\": [0, 0, 1] \"a\\\"b\"}"),
            "s.json:1:22: error P1003: invalid JSON: syntax error while parsing object - unexpected string literal; "
            "expected '}'\n");
  EXPECT_EQ(errors("{\"camera\": [0, 0 1e5]}"),
            "s.json:1:18: error P1003: invalid JSON: syntax error while parsing array - unexpected number literal; "
            "expected ']'\n");
  EXPECT_EQ(errors("[true false]"),
            "s.json:1:7: error P1003: invalid JSON: syntax error while parsing array - unexpected false literal; "
            "expected ']'\n");
  EXPECT_EQ(errors("{\"camera\": [0, 0, 1],\n"),
            "s.json:2:1: error P1003: invalid JSON: syntax error while parsing object key - unexpected end of input; "
            "expected string literal\n");
}

TEST(SceneInvalid, ErrorsBeforeASyntaxErrorAreKept) {
  EXPECT_EQ(errors(R"({"a": 1, "a": 2, "b" 3})"),
            "s.json:1:10: error P1005: /a: duplicate key 'a'; each key may appear once\n"
            "s.json:1:22: error P1003: invalid JSON: syntax error while parsing object separator - unexpected number "
            "literal; expected ':'\n");
}

TEST(SceneInvalid, DeepNesting) {
  std::string deep = "{\"camera\": " + std::string(100, '[') + std::string(100, ']') + ", \"material\": {}}";
  EXPECT_EQ(errors(deep),
            "s.json:1:75: error P1006: /camera/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/"
            "0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0: nesting is too deep; "
            "at most 64 nested arrays and objects are allowed\n");
  std::string hostile(200'000, '[');
  EXPECT_NE(errors(hostile).find("nesting is too deep"), std::string::npos);
}

TEST(SceneInvalid, InvalidUtf8) {
  EXPECT_EQ(errors("{\"name\": \"a\xFF\", \"camera\": [0, 0, 1], \"material\": {}}"),
            "s.json:1:12: error P1003: invalid JSON: syntax error while parsing value - invalid string: ill-formed UTF-8 "
            "byte; last read: '\"a\\xFF'\n");
  EXPECT_EQ(errors("{\"camera\": [0, 0, 1], \"material\": {}, \xC3\xA9: 1}"),
            "s.json:1:39: error P1003: invalid JSON: syntax error while parsing object key - invalid literal; "
            "last read: '\"material\": {}, \\xC3'; expected string literal\n");
}

TEST(SceneInvalid, CrlfLineEnds) {
  EXPECT_EQ(errors("{\r\n  \"camera\": [0, 0, 1],\r\n\r\n  \"material\": {\"shininess\": -1}\r\n}\r\n"),
            "s.json:4:29: error P1104: /material/shininess: -1 is negative; allowed: a number >= 0\n");
  EXPECT_EQ(errors("{\r\n  \"camera\": [0, 0, 1],\r\n  \"material\": {}\r\n  \"x\": 1}"),
            "s.json:4:3: error P1003: invalid JSON: syntax error while parsing object - unexpected string literal; "
            "expected '}'\n");
}

TEST(SceneInvalid, UnreadableFile) {
  std::filesystem::path missing = std::filesystem::path(PHONGC_SOURCE_DIR) / "tests/load/data/no-such-file.json";
  Result<Scene> scene = load_scene_file(missing);
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(format(scene.errors()), missing.string() + ": error P1001: cannot read the file: No such file or directory\n");

  Result<Scene> directory = load_scene_file(PHONGC_SOURCE_DIR);
  ASSERT_FALSE(directory.ok());
  EXPECT_EQ(format(directory.errors()), std::string(PHONGC_SOURCE_DIR) + ": error P1001: cannot read the file: Is a directory\n");
}

}  // namespace
}  // namespace phongc
