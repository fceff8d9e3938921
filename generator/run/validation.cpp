#include "run/validation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <string_view>

namespace phongc::run_detail {
namespace {

VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                          VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                          const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  static_cast<ValidationLog*>(user)->add(static_cast<vk::DebugUtilsMessageSeverityFlagBitsEXT>(severity),
                                         *reinterpret_cast<const vk::DebugUtilsMessengerCallbackDataEXT*>(data));
  return VK_FALSE;  // The call goes on: its result is the driver's.
}

bool has(const std::vector<vk::ExtensionProperties>& extensions, std::string_view name) {
  return std::any_of(extensions.begin(), extensions.end(),
                     [&](const vk::ExtensionProperties& e) { return name == e.extensionName.data(); });
}

}  // namespace

bool validation_wanted(std::optional<bool> requested) {
  if (requested) return *requested;
  const char* value = std::getenv("PHONGC_VALIDATION");
  if (value == nullptr) return false;
  const std::string_view v = value;
  return v == "1" || v == "true" || v == "yes" || v == "on";
}

void ValidationLog::add(vk::DebugUtilsMessageSeverityFlagBitsEXT severity,
                        const vk::DebugUtilsMessengerCallbackDataEXT& data) {
  const std::string id = data.pMessageIdName != nullptr ? data.pMessageIdName : "(no VUID)";
  // Best practices advise against the debugging extensions that validation
  // itself needs: a warning about being validated, not about phongc.
  if (id == "UNASSIGNED-BestPractices-vkCreateInstance-specialuse-extension-debugging") return;
  std::string text = fmt::format("{}: {}", id, data.pMessage != nullptr ? data.pMessage : "");
  const std::lock_guard lock(mutex_);
  if (severity == vk::DebugUtilsMessageSeverityFlagBitsEXT::eError) errors_.push_back(std::move(text));
  else warnings_.push_back(std::move(text));
}

std::vector<std::string> ValidationLog::take_errors() {
  const std::lock_guard lock(mutex_);
  return std::exchange(errors_, {});
}

std::vector<std::string> ValidationLog::take_warnings() {
  const std::lock_guard lock(mutex_);
  return std::exchange(warnings_, {});
}

Result<ValidationSetup> validation_setup(const vk::raii::Context& context) {
  const auto layers = context.enumerateInstanceLayerProperties();
  const bool installed = std::any_of(layers.begin(), layers.end(), [](const vk::LayerProperties& l) {
    return std::string_view(l.layerName.data()) == kValidationLayer;
  });
  if (!installed) return make<diag::ValidationUnavailable>(kValidationLayer);
  const auto extensions = context.enumerateInstanceExtensionProperties(std::string(kValidationLayer));
  ValidationSetup setup;
  setup.layers = {kValidationLayer};
  for (const char* name : {VK_EXT_DEBUG_UTILS_EXTENSION_NAME, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME}) {
    if (!has(extensions, name))
      return make<diag::ValidationUnavailable>(fmt::format("{} with {}", kValidationLayer, name));
    setup.extensions.push_back(name);
  }
  // Synchronisation errors fail like any other; best practices come as warnings.
  setup.enables = {vk::ValidationFeatureEnableEXT::eSynchronizationValidation,
                   vk::ValidationFeatureEnableEXT::eBestPractices};
  return setup;
}

vk::DebugUtilsMessengerCreateInfoEXT messenger_info(ValidationLog& log) {
  using Severity = vk::DebugUtilsMessageSeverityFlagBitsEXT;
  using Type = vk::DebugUtilsMessageTypeFlagBitsEXT;
  return vk::DebugUtilsMessengerCreateInfoEXT({}, Severity::eWarning | Severity::eError,
                                              Type::eGeneral | Type::eValidation | Type::ePerformance, &on_message,
                                              &log);
}

std::vector<Diagnostic> validation_errors(ValidationLog& log) {
  std::vector<Diagnostic> out;
  for (auto& message : log.take_errors()) out.push_back(make<diag::ValidationError>(message));
  return out;
}

}  // namespace phongc::run_detail
