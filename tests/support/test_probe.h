#pragma once
// A hand-written probe for the runner's tests: the probe ABI's buffers
// (common/probe_abi.h) and push constant around `body`, which computes
// `vec3 c` from `SampleRecord s` and index `i`; `declarations` go before main.
#include <string>

namespace phongc::testing_support {

inline std::string test_probe(const std::string& body, const std::string& layout = "local_size_x = 64",
                              const std::string& declarations = "") {
  return "#version 450\n"
         "layout(" +
         layout +
         ") in;\n"
         "struct SampleRecord { vec4 position; vec4 normal; vec4 color; };\n"
         "layout(std430, set = 0, binding = 0) readonly buffer Samples { SampleRecord samples[]; };\n"
         "layout(std430, set = 0, binding = 1) writeonly buffer Colors { vec4 colors[]; };\n"
         "layout(push_constant) uniform Push { uint count; } pc;\n" +
         declarations +
         "void main() {\n"
         "  uint i = gl_GlobalInvocationID.x;\n"
         "  if (i >= pc.count) return;\n"
         "  SampleRecord s = samples[i];\n"
         "  vec3 c;\n" +
         body +
         "\n"
         "  colors[i] = vec4(c, 1.0);\n"
         "}\n";
}

}  // namespace phongc::testing_support
