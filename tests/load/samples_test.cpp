#include <gtest/gtest.h>

#include <cfloat>

#include "load/load.h"

namespace phongc {
namespace {

std::string errors(std::string_view text) {
  Result<SampleSet> set = load_samples(text, "p.json");
  return set.ok() ? "<loaded>" : format(set.errors());
}

TEST(SamplesValid, ValuesAndDefaults) {
  Result<SampleSet> set = load_samples(R"({"camera": [0, 1, 2], "samples": [
    {"position": [0.1, 0.2, 0.3], "normal": [0, 1, 0], "color": [0.5, 0.25, 1]},
    {"position": [-1, 2, -3], "normal": [1, 0, 0]}]})",
                                       "p.json");
  ASSERT_TRUE(set.ok()) << format(set.errors());
  ASSERT_TRUE(set->camera.has_value());
  EXPECT_EQ(*set->camera, (Vec3{0, 1, 2}));
  ASSERT_EQ(set->samples.size(), 2u);
  EXPECT_EQ(set->samples[0].position, (std::array<float, 3>{0.1f, 0.2f, 0.3f}));
  EXPECT_EQ(set->samples[0].normal, (std::array<float, 3>{0, 1, 0}));
  EXPECT_EQ(set->samples[0].color, (std::array<float, 3>{0.5f, 0.25f, 1}));
  EXPECT_EQ(set->samples[1].position, (std::array<float, 3>{-1, 2, -3}));
  EXPECT_EQ(set->samples[1].color, (std::array<float, 3>{1, 1, 1}));
}

TEST(SamplesValid, EmptyAndWithoutCamera) {
  Result<SampleSet> set = load_samples(R"({"samples": []})", "p.json");
  ASSERT_TRUE(set.ok()) << format(set.errors());
  EXPECT_FALSE(set->camera.has_value());
  EXPECT_TRUE(set->samples.empty());
}

TEST(SamplesValid, LargestFloatFits) {
  // 3.40282347e+38 is above FLT_MAX as a double but rounds to it.
  Result<SampleSet> set = load_samples(
      R"({"samples": [{"position": [3.40282347e+38, -3.4028234663852886e38, 0], "normal": [0, 0, 1]}]})", "p.json");
  ASSERT_TRUE(set.ok()) << format(set.errors());
  EXPECT_EQ(set->samples[0].position[0], FLT_MAX);
  EXPECT_EQ(set->samples[0].position[1], -FLT_MAX);
}

TEST(SamplesInvalid, Structure) {
  EXPECT_EQ(errors("[]"), "p.json:1:1: error: (root): expected a samples object, got an empty array [P1101]\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, 1]})"), "p.json:1:1: error: (root): missing required key 'samples' [P1103]\n");
  EXPECT_EQ(errors(R"({"samples": {}})"),
            "p.json:1:13: error: /samples: expected an array of samples, got an object [P1101]\n");
  EXPECT_EQ(errors(R"({"samples": [[]]})"),
            "p.json:1:14: error: /samples/0: expected a sample object, got an empty array [P1101]\n");
  EXPECT_EQ(errors(R"({"samples": [{"position": [0, 0, 0]}]})"),
            "p.json:1:14: error: /samples/0: missing required key 'normal' [P1103]\n");
  EXPECT_EQ(errors(R"({"sample": []})"),
            "p.json:1:1: error: (root): missing required key 'samples' [P1103]\n"
            "p.json:1:2: error: /sample: unknown key 'sample'; did you mean 'samples'? allowed keys: $schema, camera, "
            "samples [P1102]\n");
  EXPECT_EQ(errors(R"({"samples": [{"position": [0, 0, 0], "normal": [0, 0, 1], "colour": [1, 1, 1]}]})"),
            "p.json:1:59: error: /samples/0/colour: unknown key 'colour'; did you mean 'color'? "
            "allowed keys: color, normal, position [P1102]\n");
}

TEST(SamplesInvalid, Values) {
  EXPECT_EQ(errors(R"({"samples": [{"position": [0, 0], "normal": [0, "1", 0], "color": [1, -0.5, 1]}]})"),
            "p.json:1:27: error: /samples/0/position: expected an array of 3 numbers [x, y, z], "
            "got an array of 2 elements [P1101]\n"
            "p.json:1:49: error: /samples/0/normal/1: expected a number, got a string [P1101]\n"
            "p.json:1:71: error: /samples/0/color/1: -0.5 is negative; allowed: a number >= 0 [P1104]\n");
  EXPECT_EQ(errors(R"({"camera": [0, 0, "z"], "samples": []})"),
            "p.json:1:19: error: /camera/2: expected a number, got a string [P1101]\n");
}

TEST(SamplesInvalid, DoesNotFitInFloat) {
  EXPECT_EQ(errors(R"({"samples": [{"position": [0, -3.5e38, 0], "normal": [0, 0, 1e300]}]})"),
            "p.json:1:31: error: /samples/0/position/1: -3.5e+38 does not fit in a 32-bit float; "
            "allowed: |x| <= 3.40282347e+38 [P1106]\n"
            "p.json:1:61: error: /samples/0/normal/2: 1e+300 does not fit in a 32-bit float; "
            "allowed: |x| <= 3.40282347e+38 [P1106]\n");
  EXPECT_EQ(
      errors(R"({"camera": [1e39, 0, 0], "samples": []})"),
      "p.json:1:13: error: /camera/0: 1e+39 does not fit in a 32-bit float; allowed: |x| <= 3.40282347e+38 [P1106]\n");
}

TEST(SamplesInvalid, ParseErrorAndUnreadableFile) {
  EXPECT_EQ(errors("{\"samples\": [}"),
            "p.json:1:14: error: invalid JSON: syntax error while parsing value - unexpected '}'; "
            "expected '[', '{', or a literal [P1003]\n");
  Result<SampleSet> missing = load_samples_file("/nonexistent/p.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(format(missing.errors()),
            "/nonexistent/p.json: error: cannot read the file: No such file or directory [P1001]\n");
}

}  // namespace
}  // namespace phongc
