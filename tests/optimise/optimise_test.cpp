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

// phongc's lists are SPIRV-Tools' own with redundancy-elimination, quadratic
// in phongc's shaders, exchanged for its per-block form (optimise.cpp).
TEST(Optimise, ListsAreSpirvToolsWithRedundancyEliminationPerBlock) {
  for (auto level : {OptimisationLevel::Performance, OptimisationLevel::Size}) {
    const auto stock = optimisation_passes(level, PassList::SpirvTools);
    const auto ours = optimisation_passes(level);
    ASSERT_EQ(ours.size(), stock.size());
    int exchanged = 0;
    for (std::size_t i = 0; i < ours.size(); ++i) {
      if (stock[i] == "--redundancy-elimination") {
        EXPECT_EQ(ours[i], "--local-redundancy-elimination");
        ++exchanged;
      } else {
        EXPECT_EQ(ours[i], stock[i]);
      }
    }
    EXPECT_GE(exchanged, 1);
  }
  EXPECT_TRUE(optimisation_passes(OptimisationLevel::None).empty());
}

// The flags rebuild the list: running them gives what SPIRV-Tools' own
// registration gives, pass for pass.
TEST(Optimise, FlagsRunAsTheirList) {
  auto stock = run_passes(compiled(), optimisation_passes(OptimisationLevel::Performance, PassList::SpirvTools));
  ASSERT_TRUE(stock.ok()) << format(stock.errors());
  auto ours = optimise_and_validate(compiled(), OptimisationLevel::Performance);
  ASSERT_TRUE(ours.ok()) << format(ours.errors());
  EXPECT_EQ(*ours, *stock);
}

// A redundancy within a block is still removed: one multiply for two.
TEST(Optimise, RedundancyWithinABlockIsRemoved) {
  auto spirv = compile_glsl(R"(#version 450
layout(location = 0) in vec2 v;
layout(location = 0) out vec4 color;
void main() {
  float a = v.x * v.y;
  float b = v.x * v.y;
  color = vec4(a, b, 0.0, 1.0);
}
)",
                            ShaderStage::Fragment);
  ASSERT_TRUE(spirv.ok());
  for (auto level : {OptimisationLevel::Performance, OptimisationLevel::Size}) {
    auto optimised = optimise_and_validate(*spirv, level);
    ASSERT_TRUE(optimised.ok()) << format(optimised.errors());
    auto text = disassemble(*optimised);
    ASSERT_TRUE(text.ok());
    std::size_t multiplies = 0;
    for (std::size_t at = text->find("OpFMul"); at != std::string::npos; at = text->find("OpFMul", at + 1))
      ++multiplies;
    EXPECT_EQ(multiplies, 1u) << *text;
  }
}

TEST(Optimise, UnknownPassIsAnOptimiserFailure) {
  auto result = run_passes(compiled(), {"--no-such-pass"});
  ASSERT_FALSE(result.ok());
  EXPECT_NE(format(result.errors()).find("spirv-opt failed"), std::string::npos) << format(result.errors());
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
