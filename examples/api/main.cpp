// Builds a scene's fragment shader with phongc's C++ library and prints
// what a renderer would use, or the diagnostics when the scene is refused.
//
//   phongc_api_example [SCENE.json]   (default: examples/studio.json)
#include <phongc/phongc.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  const char* scene = argc > 1 ? argv[1] : PHONGC_EXAMPLE_SCENE;
  phongc::Compiler compiler;  // One per program: builds may share it across threads.

  phongc::CompileOptions options;  // The CLI's defaults: frag, fp32 (or the scene's), -O, Vulkan 1.1.
  options.precision = phongc::CompileOptions::Precision::Fp32;
  const phongc::CompileResult result = compiler.build(phongc::SceneSource::file(scene), options);

  if (!result.ok()) {
    // Each diagnostic is structured (file, line, column, JSON pointer, id,
    // kind, message) and also formatted as phongc's CLI prints it.
    for (const phongc::DiagnosticMessage& d : result.diagnostics)
      std::fprintf(stderr, "%s\n  (%s at line %d, column %d, value %s)\n", d.text.c_str(), d.code.c_str(), d.line,
                   d.column, d.pointer ? d.pointer->c_str() : "-");
    return result.exit_status();
  }
  std::printf("%s: %zu bytes of SPIR-V (%zu words), %zu bytes of GLSL\n", scene, result.spirv.size() * 4,
              result.spirv.size(), result.glsl.size());

  // A refused scene: the error comes back, never as an exception.
  const phongc::CompileResult bad =
      compiler.build(phongc::SceneSource::text(R"({"camera": [0, 0, 1], "material": {"diffuse": -1}})", "inline.json"));
  std::printf("a bad scene: %s", bad.diagnostics_text().c_str());
  return 0;
}
