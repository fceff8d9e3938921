#include "compile/compile.h"

#include <gtest/gtest.h>

namespace phongc {
namespace {

const char* kCompute = R"(#version 450
layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer B { float v[]; };
void main() { v[gl_GlobalInvocationID.x] *= 2.0; }
)";

TEST(Compile, ProducesSpirvForEveryTarget) {
  // SPIR-V version word: 1.0, 1.3, 1.5, 1.6 for Vulkan 1.0 to 1.3.
  const std::pair<TargetEnv, std::uint32_t> cases[] = {{TargetEnv::Vulkan1_0, 0x00010000},
                                                       {TargetEnv::Vulkan1_1, 0x00010300},
                                                       {TargetEnv::Vulkan1_2, 0x00010500},
                                                       {TargetEnv::Vulkan1_3, 0x00010600}};
  for (const auto& [env, version] : cases) {
    auto spirv = compile_glsl(kCompute, ShaderStage::Compute, env);
    ASSERT_TRUE(spirv.ok()) << format(spirv.errors());
    EXPECT_EQ((*spirv)[0], 0x07230203u);
    EXPECT_EQ((*spirv)[1], version);
  }
}

TEST(Compile, ErrorsCarryGlslangsLog) {
  auto spirv = compile_glsl("#version 450\nvoid main() { undeclared = 1; }\n", ShaderStage::Fragment);
  ASSERT_FALSE(spirv.ok());
  const std::string message = format(spirv.errors());
  EXPECT_NE(message.find("a phongc bug"), std::string::npos) << message;
  EXPECT_NE(message.find("undeclared"), std::string::npos) << message;
}

TEST(Compile, SameSourceSameWords) {
  EXPECT_EQ(*compile_glsl(kCompute, ShaderStage::Compute), *compile_glsl(kCompute, ShaderStage::Compute));
}

}  // namespace
}  // namespace phongc
