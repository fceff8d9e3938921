#include "load/suggest.h"

#include <gtest/gtest.h>

namespace phongc::load {
namespace {

TEST(Suggest, EditDistance) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("color", "color"), 0u);
  EXPECT_EQ(edit_distance("colour", "color"), 1u);
  EXPECT_EQ(edit_distance("ambeint", "ambient"), 1u);  // A swap is one edit.
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
}

TEST(Suggest, ClosestWithinTwo) {
  std::vector<std::string_view> keys{"ambient", "color", "diffuse"};
  EXPECT_EQ(closest("colr", keys), "color");
  EXPECT_EQ(closest("difuse", keys), "diffuse");
  EXPECT_EQ(closest("texture", keys), std::nullopt);
  EXPECT_EQ(closest("clr", keys), "color");            // Two edits away.
  EXPECT_EQ(closest("colorful", keys), std::nullopt);  // Three edits away.
}

}  // namespace
}  // namespace phongc::load
