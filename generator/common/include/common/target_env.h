#pragma once
// The Vulkan version a shader is compiled, optimised and validated for
// (glslc's --target-env).
#include <optional>
#include <string_view>

namespace phongc {

enum class TargetEnv { Vulkan1_0, Vulkan1_1, Vulkan1_2, Vulkan1_3 };

inline constexpr TargetEnv kDefaultTargetEnv = TargetEnv::Vulkan1_1;

// "vulkan1.0" ... "vulkan1.3".
std::string_view name(TargetEnv env);
std::optional<TargetEnv> parse_target_env(std::string_view text);

}  // namespace phongc
