#pragma once
// What decides a build's bytes, in one spelling: the cache's key is a hash
// of these, so two scenes that differ only in white space, key order or the
// spelling of a number (1 and 1.0) share an entry, and any value that
// differs does not.
#include <phongc/phongc.hpp>

#include <string>

#include "scene/scene.h"

namespace phongc::api {

// Every value of the loaded scene: not its file name or the locations of
// its values, which only diagnostics use (and a cached build has none).
std::string canonical_form(const Scene& scene);
std::string canonical_form(const CompileOptions& options);

}  // namespace phongc::api
