#pragma once
#include <optional>
#include <string>

namespace phongc::api {

// What identifies this build of phongc: its version, the tools' versions
// and a hash of the running executable (which holds phongc's code and
// templates), computed once per process. None when the executable cannot
// be read.
const std::optional<std::string>& build_id();

}  // namespace phongc::api
