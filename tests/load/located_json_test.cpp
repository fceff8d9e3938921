// Checks that the offsets recorded beside nlohmann's DOM point at the first
// byte of each token, in the cases where deriving them from the SAX events is
// delicate: escapes, multi-byte characters, numbers (read one byte past their
// end), nesting, CRLF and a byte order mark.
#include <gtest/gtest.h>

#include <string>

#include "load/line_index.h"
#include "load/located_json.h"

namespace phongc::load {
namespace {

// The text at the offset recorded for `pointer`, as long as `token`.
std::string value_token(const LocatedJson& d, std::string_view text, const std::string& pointer,
                        std::string_view token) {
  auto found = d.value_offsets.find(pointer);
  if (found == d.value_offsets.end()) return "<no value at " + pointer + ">";
  return std::string(text.substr(found->second, token.size()));
}

std::string key_token(const LocatedJson& d, std::string_view text, const std::string& pointer, std::string_view token) {
  auto found = d.key_offsets.find(pointer);
  if (found == d.key_offsets.end()) return "<no key at " + pointer + ">";
  return std::string(text.substr(found->second, token.size()));
}

#define EXPECT_VALUE(pointer, token) EXPECT_EQ(value_token(d, text, pointer, token), token)
#define EXPECT_KEY(pointer, token) EXPECT_EQ(key_token(d, text, pointer, token), token)

TEST(LocatedJson, KeysAndStringsWithEscapes) {
  std::string text = R"( {"a\"b" : "x\\\"y\u00e9" ,"é":"\\","c":"\/"})";
  LocatedJson d = parse_located(text);
  ASSERT_TRUE(d.complete);
  EXPECT_VALUE("", "{");
  EXPECT_KEY("/a\"b", R"("a\"b")");
  EXPECT_VALUE("/a\"b", R"("x\\\"y\u00e9")");
  EXPECT_KEY("/é", R"("é")");
  EXPECT_VALUE("/é", R"("\\")");
  EXPECT_KEY("/c", R"("c")");
  EXPECT_VALUE("/c", R"("\/")");
  EXPECT_EQ(d.root["a\"b"], "x\\\"y\xC3\xA9");
}

TEST(LocatedJson, NumbersAndLiterals) {
  std::string text = "[1,22 , -3.5e+2,4,true,false,null,0.5E-1,\n18446744073709551616]";
  LocatedJson d = parse_located(text);
  ASSERT_TRUE(d.complete);
  EXPECT_VALUE("/0", "1");
  EXPECT_VALUE("/1", "22");
  EXPECT_VALUE("/2", "-3.5e+2");
  EXPECT_VALUE("/3", "4");
  EXPECT_VALUE("/4", "true");
  EXPECT_VALUE("/5", "false");
  EXPECT_VALUE("/6", "null");
  EXPECT_VALUE("/7", "0.5E-1");
  EXPECT_VALUE("/8", "18446744073709551616");
}

TEST(LocatedJson, NumberAtEndOfText) {
  for (std::string text : {"42", "42 ", " 42\n"}) {
    LocatedJson d = parse_located(text);
    ASSERT_TRUE(d.complete) << text;
    EXPECT_VALUE("", "42");
  }
}

TEST(LocatedJson, NestedArraysAndObjects) {
  std::string text = R"([[1,[2]],[[]],{"k":[{"m":[3, {}]}]},3])";
  LocatedJson d = parse_located(text);
  ASSERT_TRUE(d.complete);
  EXPECT_VALUE("/0", "[1,[2]]");
  EXPECT_VALUE("/0/1/0", "2");
  EXPECT_VALUE("/1/0", "[]");
  EXPECT_VALUE("/2/k/0/m", "[3, {}]");
  EXPECT_VALUE("/2/k/0/m/1", "{}");
  EXPECT_VALUE("/3", "3");
  EXPECT_KEY("/2/k/0/m", R"("m")");
}

TEST(LocatedJson, PointerEscapesKeys) {
  std::string text = R"({"a/b~c": {"": 1}})";
  LocatedJson d = parse_located(text);
  ASSERT_TRUE(d.complete);
  EXPECT_KEY("/a~1b~0c", R"("a/b~c")");
  EXPECT_VALUE("/a~1b~0c/", "1");
}

TEST(LocatedJson, ByteOrderMarkIsSkipped) {
  std::string text = "\xEF\xBB\xBF {\"a\": 1}";
  LocatedJson d = parse_located(text);
  ASSERT_TRUE(d.complete);
  EXPECT_VALUE("", "{");
  EXPECT_VALUE("/a", "1");
}

TEST(LocatedJson, DuplicateKeyKeepsFirstValueAndLocatesSecond) {
  std::string text = R"({"a": 1, "b": {"c": 2}, "a": [3, {"a": 4, "a": 5}]})";
  LocatedJson d = parse_located(text);
  ASSERT_TRUE(d.complete);
  EXPECT_EQ(d.root["a"], 1);
  EXPECT_VALUE("/a", "1");
  EXPECT_KEY("/a", R"("a": 1)");
  ASSERT_EQ(d.errors.size(), 2u);
  EXPECT_EQ(d.errors[0].offset, text.find(R"("a": [)"));
  EXPECT_EQ(d.errors[0].diagnostic.pointer, "/a");
  EXPECT_EQ(d.errors[0].diagnostic.message, "duplicate key 'a'; each key may appear once");
  // Duplicates are found inside a discarded value too.
  EXPECT_EQ(d.errors[1].offset, text.find(R"("a": 5)"));
  EXPECT_EQ(d.errors[1].diagnostic.pointer, "/a/1/a");
}

TEST(LocatedJson, DepthIsCapped) {
  std::string ok = std::string(kMaxDepth, '[') + std::string(kMaxDepth, ']');
  EXPECT_TRUE(parse_located(ok).complete);

  std::string deep = std::string(kMaxDepth + 1, '[') + std::string(kMaxDepth + 1, ']');
  LocatedJson d = parse_located(deep);
  EXPECT_FALSE(d.complete);
  ASSERT_EQ(d.errors.size(), 1u);
  EXPECT_EQ(d.errors[0].offset, kMaxDepth);
  EXPECT_EQ(d.errors[0].diagnostic.message, "nesting is too deep; at most 64 nested arrays and objects are allowed");

  std::string hostile(1'000'000, '[');
  EXPECT_FALSE(parse_located(hostile).complete);
  std::string objects;
  for (int i = 0; i < 100'000; ++i) objects += "{\"a\":";
  EXPECT_FALSE(parse_located(objects).complete);
}

TEST(LineIndex, CountsLineBreaksOfEveryStyle) {
  LineIndex lines("ab\ncd\r\nef\rgh");
  EXPECT_EQ(lines.locate(0).line, 1);
  EXPECT_EQ(lines.locate(1).column, 2);
  EXPECT_EQ(lines.locate(2).line, 1);  // The '\n' ends line 1.
  EXPECT_EQ(lines.locate(3).line, 2);
  EXPECT_EQ(lines.locate(3).column, 1);
  EXPECT_EQ(lines.locate(6).line, 2);  // '\n' of "\r\n" still on line 2.
  EXPECT_EQ(lines.locate(7).line, 3);
  EXPECT_EQ(lines.locate(7).column, 1);
  EXPECT_EQ(lines.locate(10).line, 4);
  EXPECT_EQ(lines.locate(11).column, 2);
  EXPECT_EQ(lines.locate(12).line, 4);  // One past the end, where end-of-input errors point.
  EXPECT_EQ(lines.locate(12).column, 3);
}

}  // namespace
}  // namespace phongc::load
