#pragma once
// Private to the run stage: how a failed Vulkan call becomes a message. Inside
// the runners a failure is thrown (VulkanFailure, or std::runtime_error for
// what is not a Vulkan result), and guarded() turns it into a diagnostic at
// the public API's boundary.
#include <fmt/format.h>

#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vulkan/vulkan_raii.hpp>

#include "common/diagnostic.h"
#include "run/validation.h"

namespace phongc::run_detail {

// A failed Vulkan call, already worded for the user ("vkCreateDevice failed:
// ErrorInitializationFailed").
struct VulkanFailure : std::runtime_error {
  VulkanFailure(std::string message, vk::Result result) : std::runtime_error(std::move(message)), result(result) {}
  vk::Result result;
};

inline vk::Result result_of(const vk::SystemError& e) { return static_cast<vk::Result>(e.code().value()); }

// Runs `f`, naming the Vulkan entry point if Vulkan-Hpp throws.
template <class F>
decltype(auto) vk_call(std::string_view name, F&& f) {
  try {
    return std::forward<F>(f)();
  } catch (const vk::SystemError& e) {
    throw VulkanFailure(fmt::format("{} failed: {}", name, vk::to_string(result_of(e))), result_of(e));
  }
}

// Runs `f` on a usable device, turning every failure into a diagnostic; a
// lost device makes it unusable from then on (`broken` is set). `State` has
// `validation` (a ValidationLog pointer, null without validation) and
// `broken` (std::optional<std::string>).
template <class T, class State, class F>
Result<T> guarded(State& state, const char* what, F&& f) {
  try {
    Result<T> result = std::forward<F>(f)();
    // Whatever the driver did, a call the layer reports as invalid fails.
    if (state.validation)
      if (auto errors = validation_errors(*state.validation); !errors.empty()) return errors;
    return result;
  } catch (const VulkanFailure& e) {
    if (e.result == vk::Result::eErrorDeviceLost) state.broken = e.what();
    return make<diag::VulkanCallFailed>(e.what());
  } catch (const std::exception& e) {
    return make<diag::VulkanCallFailed>(e.what());
  } catch (...) {
    return make<diag::VulkanCallFailed>(fmt::format("{} failed with an unknown exception", what));
  }
}

}  // namespace phongc::run_detail
