#pragma once
// The Khronos validation layer for the runner (--validation,
// PHONGC_VALIDATION=1): lavapipe forgives what GPU drivers do not, so every
// Vulkan call phongc makes can be checked against the specification, and any
// error it reports fails the run with the message and its VUID.
#include <mutex>
#include <optional>
#include <string>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

#include "common/diagnostic.h"

namespace phongc::run_detail {

inline constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

// Whether validation was asked for: `requested` when given, else the
// environment's PHONGC_VALIDATION (1, true, yes or on).
bool validation_wanted(std::optional<bool> requested);

// What the debug-utils messenger heard, filled from whichever thread the
// layer calls back on. Errors fail the run; warnings (best practices among
// them) are reported but do not.
class ValidationLog {
 public:
  void add(vk::DebugUtilsMessageSeverityFlagBitsEXT severity, const vk::DebugUtilsMessengerCallbackDataEXT& data);
  // Each message "VUID-...: text", in the order heard, and forgets them.
  std::vector<std::string> take_errors();
  std::vector<std::string> take_warnings();

 private:
  std::mutex mutex_;
  std::vector<std::string> errors_;
  std::vector<std::string> warnings_;
};

// The layer, its extensions and the validation features to enable; what is
// missing when the layer is not installed (a device diagnostic, exit 1).
struct ValidationSetup {
  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  std::vector<vk::ValidationFeatureEnableEXT> enables;
};
Result<ValidationSetup> validation_setup(const vk::raii::Context& context);

// The messenger's create info, reporting warnings and errors into `log`;
// also chained into vkCreateInstance so instance creation is checked.
vk::DebugUtilsMessengerCreateInfoEXT messenger_info(ValidationLog& log);

// The errors heard since the last call, as one diagnostic each (none: empty).
std::vector<Diagnostic> validation_errors(ValidationLog& log);

}  // namespace phongc::run_detail
