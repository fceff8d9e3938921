#include "common/cpp_identifier.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "support/temp_dir.h"

namespace phongc {
namespace {

TEST(CppIdentifier, RefusesWhatCannotBeDeclaredAtGlobalScope) {
  for (const char* name : {"", "9lives", "a-b", "a b", "é"})
    EXPECT_EQ(identifier_refusal(name), "is not an identifier") << name;
  for (const char* name :
       {"int", "class", "and", "xor_eq", "co_await", "char8_t", "requires", "std", "posix", "main", "linux", "unix"})
    EXPECT_EQ(identifier_refusal(name), "is a C++ keyword or a name taken at global scope") << name;
  for (const char* name : {"a__b", "__x", "_Upper"}) EXPECT_TRUE(identifier_refusal(name)) << name;
  EXPECT_EQ(identifier_refusal("_lower"), "is reserved at global scope: it starts with '_'");
  for (const char* name :
       {"uint32_t", "int_least8_t", "uint_fast64_t", "intptr_t", "uintmax_t", "INT8_MAX", "UINT64_C", "INT_FAST16_MIN",
        "INTMAX_MAX", "SIZE_MAX", "WCHAR_MIN", "PTRDIFF_MAX", "INT32_WIDTH", "WINT_WIDTH"})
    EXPECT_EQ(identifier_refusal(name), "is declared at global scope by <cstdint>") << name;
  for (const char* name : {"kStudio", "studio_frag_spv", "a_b", "x", "Int", "uint32", "override", "final", "size_t"})
    EXPECT_EQ(identifier_refusal(name), std::nullopt) << name;
}

TEST(CppIdentifier, AnyTextBecomesAnAcceptedName) {
  EXPECT_EQ(identifier_from("studio.frag.spv", "phongc_"), "studio_frag_spv");  // Plain names unchanged.
  EXPECT_EQ(identifier_from("3d_hall.frag.spv", "phongc_"), "phongc_3d_hall_frag_spv");
  EXPECT_EQ(identifier_from("class", "phongc_"), "class_");
  EXPECT_EQ(identifier_from("uint32_t", "phongc_"), "uint32_t_");
  EXPECT_EQ(identifier_from("__Hidden..name--", "phongc_"), "Hidden_name_");
  EXPECT_EQ(identifier_from("...", "phongc_"), "phongc_");
  EXPECT_EQ(identifier_from("phongc_a__b", ""), "phongc_a_b");
  for (const char* text : {"", "_", "9", "main", "std", "a\nb", "\xff", "__", "_A", "INT8_MAX", "x__"})
    EXPECT_EQ(identifier_refusal(identifier_from(text, "phongc_")), std::nullopt) << text;
}

// What a compiler says of a header declaring each name as --embed does.
bool compiles(const std::string& compiler, const std::string& flags, const std::vector<std::string>& names) {
  testing_support::TempDir dir;
  const auto source = dir.path() / "names.cpp";
  std::ofstream out(source);
  out << "#include <cstdint>\n";
  for (const auto& name : names) out << "inline constexpr std::uint32_t " << name << "[] = {1u};\n";
  out.close();
  // GNU mode, the compilers' default, defines the most macros (linux, INT8_WIDTH).
  const std::string command =
      compiler + " -std=gnu++17 -fsyntax-only -Werror " + flags + " '" + source.string() + "' > /dev/null 2>&1";
  return std::system(command.c_str()) == 0;
}

// The accepted names, and those made from hostile text, declare cleanly
// where the embed header puts them; each refused one does not (with clang's
// -Wreserved-identifier for the reserved ones), so the refusals are needed.
TEST(CppIdentifier, AcceptedNamesCompileAndRefusedOnesDoNot) {
  std::vector<std::string> accepted{"kStudio", "studio_frag_spv", "override", "size_t"};
  for (const char* text :
       {"3d_hall.frag.spv", "class", "uint32_t", "__Hidden..name--", "main", "INT8_MAX", "linux", "INT32_WIDTH"})
    accepted.push_back(identifier_from(text, "phongc_"));
  const std::string clang_flags = "-Wreserved-identifier";
  ASSERT_TRUE(compiles(PHONGC_CXX_COMPILER, "", accepted));
  const bool have_clang = std::system("clang++ --version > /dev/null 2>&1") == 0;
  if (have_clang) {
    EXPECT_TRUE(compiles("clang++", clang_flags, accepted));
  }
  for (const char* refused : {"int", "class", "std", "main", "uint32_t", "INT8_MAX", "and", "linux", "INT32_WIDTH"})
    EXPECT_FALSE(compiles(PHONGC_CXX_COMPILER, "", {refused})) << refused;
  if (!have_clang) GTEST_SKIP() << "clang++ not installed: the reserved names are not compiled";
  for (const char* reserved : {"_lower", "_Upper", "a__b"})
    EXPECT_FALSE(compiles("clang++", clang_flags, {reserved})) << reserved;
}

}  // namespace
}  // namespace phongc
