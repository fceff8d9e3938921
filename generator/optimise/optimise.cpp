#include "optimise/optimise.h"

#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

#include <string>

namespace phongc {
namespace {

spv_target_env spirv_tools_env(TargetEnv env) {
  switch (env) {
    case TargetEnv::Vulkan1_0: return SPV_ENV_VULKAN_1_0;
    case TargetEnv::Vulkan1_1: return SPV_ENV_VULKAN_1_1;
    case TargetEnv::Vulkan1_2: return SPV_ENV_VULKAN_1_2;
    case TargetEnv::Vulkan1_3: return SPV_ENV_VULKAN_1_3;
  }
  return SPV_ENV_VULKAN_1_1;
}

// SPIRV-Tools reports through one message consumer; this one keeps the text
// of every message so a failure carries all of them.
spvtools::MessageConsumer collect_into(std::string& log) {
  return [&log](spv_message_level_t, const char*, const spv_position_t& position, const char* message) {
    log += "  at instruction " + std::to_string(position.index) + ": " + message + "\n";
  };
}

Result<bool> validate(const spvtools::SpirvTools& tools, const std::vector<std::uint32_t>& spirv,
                      const std::string& log, const char* what) {
  if (!tools.Validate(spirv)) return make<diag::InvalidSpirv>(what, log);
  return true;
}

}  // namespace

Result<std::vector<std::uint32_t>> optimise_and_validate(const std::vector<std::uint32_t>& spirv,
                                                         OptimisationLevel level, TargetEnv env) {
  std::string log;
  spvtools::SpirvTools tools(spirv_tools_env(env));
  tools.SetMessageConsumer(collect_into(log));
  if (auto ok = validate(tools, spirv, log, "the compiled module"); !ok) return ok.errors();
  if (level == OptimisationLevel::None) return spirv;

  spvtools::Optimizer optimizer(spirv_tools_env(env));
  optimizer.SetMessageConsumer(collect_into(log));
  if (level == OptimisationLevel::Performance) optimizer.RegisterPerformancePasses();
  else optimizer.RegisterSizePasses();
  std::vector<std::uint32_t> optimised;
  if (!optimizer.Run(spirv.data(), spirv.size(), &optimised))
    return make<diag::OptimiserFailed>(log);
  if (auto ok = validate(tools, optimised, log, "the optimised module"); !ok) return ok.errors();
  return optimised;
}

Result<std::string> disassemble(const std::vector<std::uint32_t>& spirv, TargetEnv env) {
  std::string log;
  spvtools::SpirvTools tools(spirv_tools_env(env));
  tools.SetMessageConsumer(collect_into(log));
  std::string text;
  if (!tools.Disassemble(spirv, &text,
                         SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES | SPV_BINARY_TO_TEXT_OPTION_INDENT))
    return make<diag::Misuse>("cannot disassemble:\n" + log);
  return text;
}

}  // namespace phongc
