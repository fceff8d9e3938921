#include <fmt/format.h>
#include <glslang/Public/ShaderLang.h>
#include <spirv-tools/libspirv.h>
#include <vulkan/vulkan_core.h>
#include <phongc/phongc.hpp>

namespace phongc {

std::string version() {
  const glslang::Version glslang = glslang::GetVersion();
  return fmt::format("phongc {}\nglslang {}.{}.{}{}\nSPIRV-Tools {}\nVulkan headers {}.{}.{}", PHONGC_VERSION,
                     glslang.major, glslang.minor, glslang.patch, glslang.flavor, spvSoftwareVersionString(),
                     VK_API_VERSION_MAJOR(VK_HEADER_VERSION_COMPLETE), VK_API_VERSION_MINOR(VK_HEADER_VERSION_COMPLETE),
                     VK_API_VERSION_PATCH(VK_HEADER_VERSION_COMPLETE));
}

}  // namespace phongc
