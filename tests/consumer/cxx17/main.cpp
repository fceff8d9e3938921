// A scene built by phongc's C++ API from a C++17 program.
#include <phongc/phongc.hpp>

#include <cstdio>

static_assert(__cplusplus == 201703L, "built as C++17, as an engine pinned to it");

int main() {
  phongc::CompileOptions options;
  options.stage = phongc::Stage::Vertex;
  if (options == phongc::CompileOptions{} || !(options != phongc::CompileOptions{})) {
    std::fputs("CompileOptions compares wrongly\n", stderr);
    return 1;
  }
  const phongc::Compiler compiler;
  const phongc::CompileResult result = compiler.build(phongc::SceneSource::file(HELLO_SCENE));
  if (!result.ok()) {
    std::fputs(result.diagnostics_text().c_str(), stderr);
    return 1;
  }
  std::printf("%zu words of SPIR-V\n", result.spirv.size());
  return result.spirv.empty() ? 1 : 0;
}
