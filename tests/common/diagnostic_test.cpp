#include "common/diagnostic.h"

#include <gtest/gtest.h>

namespace phongc {
namespace {

TEST(Diagnostic, FullFormIsFileLineColumnPointerMessage) {
  EXPECT_EQ(format(Diagnostic{"scene.json", {3, 14}, "/material/ambient", "-1 is negative"}),
            "scene.json:3:14: error: /material/ambient: -1 is negative");
}

TEST(Diagnostic, UnknownPartsAreLeftOut) {
  EXPECT_EQ(format(Diagnostic{"scene.json", {}, std::nullopt, "cannot read"}), "scene.json: error: cannot read");
  EXPECT_EQ(format(internal_error("boom")), "error: boom");
  EXPECT_EQ(format(Diagnostic{"s.json", {1, 1}, "", "expected an object"}),
            "s.json:1:1: error: (root): expected an object");
}

TEST(Result, HoldsAValueOrDiagnostics) {
  Result<int> good = 4;
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(*good, 4);
  Result<int> bad = internal_error("no");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.errors().size(), 1u);
}

}  // namespace
}  // namespace phongc
