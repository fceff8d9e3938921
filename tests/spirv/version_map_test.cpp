// common/target_env.h's map, against what glslang writes for each
// environment and what SPIRV-Tools calls it.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "compile/compile.h"
#include "spirv/module.h"

namespace phongc {
namespace {

constexpr TargetEnv kEveryEnv[] = {TargetEnv::Vulkan1_0, TargetEnv::Vulkan1_1, TargetEnv::Vulkan1_2,
                                   TargetEnv::Vulkan1_3};

std::uint32_t vk_version(std::uint32_t major, std::uint32_t minor, std::uint32_t patch = 0) {
  return (major << 22) | (minor << 12) | patch;  // VK_MAKE_API_VERSION(0, major, minor, patch).
}

TEST(VersionMapTest, VulkanAndSpirvVersions) {
  EXPECT_EQ(vulkan_api_version(TargetEnv::Vulkan1_0), vk_version(1, 0));
  EXPECT_EQ(vulkan_api_version(TargetEnv::Vulkan1_3), vk_version(1, 3));
  EXPECT_EQ(spirv_version(TargetEnv::Vulkan1_0), 0x00010000u);
  EXPECT_EQ(spirv_version(TargetEnv::Vulkan1_1), 0x00010300u);
  EXPECT_EQ(spirv_version(TargetEnv::Vulkan1_2), 0x00010500u);
  EXPECT_EQ(spirv_version(TargetEnv::Vulkan1_3), 0x00010600u);
}

TEST(VersionMapTest, NewestEnvironmentOfADevice) {
  EXPECT_EQ(newest_target_env(vk_version(1, 0, 250)), TargetEnv::Vulkan1_0);
  EXPECT_EQ(newest_target_env(vk_version(1, 1)), TargetEnv::Vulkan1_1);
  EXPECT_EQ(newest_target_env(vk_version(1, 2, 197)), TargetEnv::Vulkan1_2);
  EXPECT_EQ(newest_target_env(vk_version(1, 3, 255)), TargetEnv::Vulkan1_3);
  EXPECT_EQ(newest_target_env(vk_version(1, 4)), TargetEnv::Vulkan1_3);
  EXPECT_EQ(newest_target_env(vk_version(2, 0)), TargetEnv::Vulkan1_3);
  for (const TargetEnv env : kEveryEnv) EXPECT_EQ(newest_target_env(vulkan_api_version(env)), env) << name(env);
}

TEST(VersionMapTest, GlslangWritesTheMappedVersion) {
  for (const TargetEnv env : kEveryEnv) {
    const auto spirv =
        compile_glsl("#version 450\nlayout(local_size_x = 1) in;\nvoid main() {}\n", ShaderStage::Compute, env);
    ASSERT_TRUE(spirv.ok()) << name(env) << ": " << format(spirv.errors());
    const auto module = spirv::read_module(*spirv);
    ASSERT_TRUE(module.ok()) << format(module.errors());
    EXPECT_EQ(module->version, spirv_version(env)) << name(env);
  }
}

TEST(VersionMapTest, SpirvToolsEnvironments) {
  EXPECT_EQ(spirv::tools_env(TargetEnv::Vulkan1_0), SPV_ENV_VULKAN_1_0);
  EXPECT_EQ(spirv::tools_env(TargetEnv::Vulkan1_1), SPV_ENV_VULKAN_1_1);
  EXPECT_EQ(spirv::tools_env(TargetEnv::Vulkan1_2), SPV_ENV_VULKAN_1_2);
  EXPECT_EQ(spirv::tools_env(TargetEnv::Vulkan1_3), SPV_ENV_VULKAN_1_3);
}

}  // namespace
}  // namespace phongc
