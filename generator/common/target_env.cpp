#include "common/target_env.h"

#include <array>
#include <utility>

namespace phongc {
namespace {
constexpr std::array<std::pair<TargetEnv, std::string_view>, 4> kNames{{
    {TargetEnv::Vulkan1_0, "vulkan1.0"},
    {TargetEnv::Vulkan1_1, "vulkan1.1"},
    {TargetEnv::Vulkan1_2, "vulkan1.2"},
    {TargetEnv::Vulkan1_3, "vulkan1.3"},
}};
}  // namespace

std::string_view name(TargetEnv env) {
  for (const auto& [e, n] : kNames)
    if (e == env) return n;
  return "vulkan1.1";
}

std::optional<TargetEnv> parse_target_env(std::string_view text) {
  for (const auto& [e, n] : kNames)
    if (n == text) return e;
  return std::nullopt;
}

}  // namespace phongc
