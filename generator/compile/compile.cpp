#include "compile/compile.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <mutex>

namespace phongc {
namespace {

// glslang's built-in symbol tables are process-wide; building them is the
// ~170 ms first-compile cost, paid once and kept until exit.
void initialise_glslang_once() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

glslang::EShTargetClientVersion client_version(TargetEnv env) {
  switch (env) {
    case TargetEnv::Vulkan1_0: return glslang::EShTargetVulkan_1_0;
    case TargetEnv::Vulkan1_1: return glslang::EShTargetVulkan_1_1;
    case TargetEnv::Vulkan1_2: return glslang::EShTargetVulkan_1_2;
    case TargetEnv::Vulkan1_3: return glslang::EShTargetVulkan_1_3;
  }
  return glslang::EShTargetVulkan_1_1;
}

// The SPIR-V version each Vulkan version guarantees (glslc's defaults).
glslang::EShTargetLanguageVersion spirv_version(TargetEnv env) {
  switch (env) {
    case TargetEnv::Vulkan1_0: return glslang::EShTargetSpv_1_0;
    case TargetEnv::Vulkan1_1: return glslang::EShTargetSpv_1_3;
    case TargetEnv::Vulkan1_2: return glslang::EShTargetSpv_1_5;
    case TargetEnv::Vulkan1_3: return glslang::EShTargetSpv_1_6;
  }
  return glslang::EShTargetSpv_1_3;
}

}  // namespace

Result<std::vector<std::uint32_t>> compile_glsl(const std::string& glsl, ShaderStage stage, TargetEnv env) {
  initialise_glslang_once();
  const EShLanguage language = stage == ShaderStage::Fragment ? EShLangFragment : EShLangCompute;

  glslang::TShader shader(language);
  const char* source = glsl.c_str();
  const char* source_name = stage == ShaderStage::Fragment ? "generated.frag" : "generated.comp";
  shader.setStringsWithLengthsAndNames(&source, nullptr, &source_name, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, language, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, client_version(env));
  shader.setEnvTarget(glslang::EShTargetSpv, spirv_version(env));

  const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
  if (!shader.parse(GetDefaultResources(), 450, ENoProfile, false, false, messages)) {
    return make<diag::GlslDoesNotCompile>(shader.getInfoLog());
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) {
    return make<diag::GlslDoesNotLink>(program.getInfoLog());
  }

  std::vector<std::uint32_t> spirv;
  spv::SpvBuildLogger logger;
  glslang::SpvOptions options;
  options.generateDebugInfo = false;  // No source text or paths: output is machine independent.
  options.disableOptimizer = true;    // The optimise stage runs SPIRV-Tools itself.
  options.validate = false;           // So does validation.
  glslang::GlslangToSpv(*program.getIntermediate(language), spirv, &logger, &options);
  if (spirv.empty()) return make<diag::GlslDoesNotCompile>("glslang produced no SPIR-V: " + logger.getAllMessages());
  return spirv;
}

}  // namespace phongc
