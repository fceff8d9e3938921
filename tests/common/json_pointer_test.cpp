// nearest_place: a pointer's own place, else its nearest enclosing value's.
#include "common/json_pointer.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <unordered_map>

namespace phongc {
namespace {

TEST(NearestPlace, FindsThePointerItself) {
  const std::map<std::string, int> places{{"", 1}, {"/a", 2}, {"/a/b", 3}};
  ASSERT_NE(nearest_place(places, "/a/b"), nullptr);
  EXPECT_EQ(*nearest_place(places, "/a/b"), 3);
  EXPECT_EQ(*nearest_place(places, ""), 1);
}

TEST(NearestPlace, FallsBackToTheNearestEnclosingValue) {
  const std::unordered_map<std::string, std::size_t> places{{"", 0}, {"/a", 7}};
  EXPECT_EQ(*nearest_place(places, "/a/b/0"), 7u);
  EXPECT_EQ(*nearest_place(places, "/ab"), 0u);  // "/a" is a sibling of "/ab", not its parent.
  EXPECT_EQ(*nearest_place(places, "/c"), 0u);
}

TEST(NearestPlace, NullWhenNotEvenTheRootHasAPlace) {
  const std::map<std::string, int> places{{"/a", 2}};
  EXPECT_EQ(nearest_place(places, "/b/c"), nullptr);
  EXPECT_EQ(nearest_place(places, ""), nullptr);
  EXPECT_EQ(*nearest_place(places, "/a/x"), 2);
}

}  // namespace
}  // namespace phongc
