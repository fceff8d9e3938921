#pragma once
// The GLSL templates of templates/, embedded at build time.
#include <string_view>

namespace phongc::templates {
extern const std::string_view lighting;  // Partial shared by both stages.
extern const std::string_view fragment;
extern const std::string_view vertex;
extern const std::string_view probe;
}  // namespace phongc::templates
