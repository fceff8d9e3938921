#include "optimise/optimise.h"

#include <gtest/gtest.h>

#include "compile/compile.h"

namespace phongc {
namespace {

// Constant-foldable work the optimiser must remove.
const char* kFoldable = R"(#version 450
layout(location = 0) out vec4 color;
float square(float x) { return x * x; }
void main() {
  float unused = square(3.0) * 7.0;
  color = vec4(square(0.5), square(2.0), 0.0, 1.0);
}
)";

std::vector<std::uint32_t> compiled() {
  auto spirv = compile_glsl(kFoldable, ShaderStage::Fragment);
  EXPECT_TRUE(spirv.ok());
  return *spirv;
}

TEST(Optimise, PerformancePassesFoldAndStillValidate) {
  auto optimised = optimise_and_validate(compiled(), OptimisationLevel::Performance);
  ASSERT_TRUE(optimised.ok()) << format(optimised.errors());
  EXPECT_LT(optimised->size(), compiled().size());
  auto text = disassemble(*optimised);
  ASSERT_TRUE(text.ok());
  EXPECT_EQ(text->find("OpFunctionCall"), std::string::npos) << *text;  // square() inlined and folded.
  EXPECT_NE(text->find("OpEntryPoint Fragment"), std::string::npos);
}

TEST(Optimise, NoneOnlyValidates) {
  auto same = optimise_and_validate(compiled(), OptimisationLevel::None);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(*same, compiled());
}

TEST(Optimise, InvalidModuleIsRefusedWithTheValidatorsMessage) {
  std::vector<std::uint32_t> broken = compiled();
  broken.resize(broken.size() - 3);  // Cut into the last instructions.
  auto result = optimise_and_validate(broken, OptimisationLevel::Performance);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(format(result.errors()).find("is not valid SPIR-V"), std::string::npos) << format(result.errors());
}

}  // namespace
}  // namespace phongc
