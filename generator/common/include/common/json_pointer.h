#pragma once
// Finding where a JSON pointer's value was written, in a table of places
// keyed by pointer (byte offsets while a file is read, line:column after).
#include <string>
#include <string_view>

namespace phongc {

// The place recorded for `pointer`, or else for the nearest enclosing value
// that has one (a key left out, a value given on the command line, a member
// whose key holds the error); null when not even the root has one. `/a/b`
// encloses `/a/b/c`: RFC 6901 escapes every '/' inside a key as "~1".
template <class Places>
const typename Places::mapped_type* nearest_place(const Places& places, std::string_view pointer) {
  for (std::string at(pointer);;) {
    if (auto it = places.find(at); it != places.end()) return &it->second;
    if (at.empty()) return nullptr;
    const std::size_t slash = at.rfind('/');
    at.resize(slash == std::string::npos ? 0 : slash);
  }
}

}  // namespace phongc
