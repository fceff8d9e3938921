// phongc build SCENE.json -o OUT.spv [--glsl OUT.glsl] [--stage frag|vert|comp] [-O...] [-MD] [-MF FILE]
#include <fmt/format.h>

#include <memory>

#include "analyse/plan.h"
#include "cli/commands.h"
#include "cli/support.h"
#include "common/atomic_output.h"
#include "emit/reflection.h"
#include "emit/values_header.h"
#include "load/load.h"
#include "load/printable.h"

namespace phongc::cli {
namespace {

struct BuildArguments {
  std::string scene;
  std::string output;
  std::string glsl;
  std::string header;
  std::string reflection;
  std::string stage = "frag";
  bool depfile = false;
  std::string depfile_path;
  BuildFlags flags;
};

std::string bytes_of(const std::vector<std::uint32_t>& words) {
  return std::string(reinterpret_cast<const char*>(words.data()), words.size() * sizeof(std::uint32_t));
}

// Make's syntax, as GNU Make and Ninja both read depfiles: spaces and '#'
// escaped with a backslash, '$' doubled. A newline has no escape, and ':'
// has one for Make (\:) that Ninja reads as two characters: both refused.
Result<std::string> make_escaped(const std::string& path) {
  if (path.find_first_of(std::string("\n\r:", 3)) != std::string::npos)
    return make<diag::UnwritableDepfilePath>(load::printable(path));
  std::string out;
  for (char c : path) {
    if (c == ' ' || c == '#') out += '\\';
    if (c == '$') out += '$';
    out += c;
  }
  return out;
}

int build(const BuildArguments& args) {
  auto scene = load_scene_file(args.scene);
  if (!scene) return fail(scene.errors());
  auto plan = plan_for(*scene, args.flags);
  if (!plan) return fail(plan.errors());
  const ShaderStage stage = args.stage == "comp"   ? ShaderStage::Compute
                           : args.stage == "vert" ? ShaderStage::Vertex
                                                  : ShaderStage::Fragment;
  auto shader = build_shader(*plan, stage, args.flags.options());
  if (!shader) return fail(shader.errors());
  std::vector<OutputFile> outputs{{args.output, bytes_of(shader->spirv), "-o"}};
  if (!args.glsl.empty()) outputs.push_back({args.glsl, shader->glsl, "--glsl"});
  if (!args.header.empty()) outputs.push_back({args.header, emit_values_header(*plan), "--header"});
  if (!args.reflection.empty()) outputs.push_back({args.reflection, emit_reflection(*plan, stage), "--reflection"});
  if (args.depfile || !args.depfile_path.empty()) {
    // The shader depends on the scene alone: templates are compiled into phongc.
    const std::string path = args.depfile_path.empty() ? args.output + ".d" : args.depfile_path;
    auto target = make_escaped(args.output);
    auto prerequisite = make_escaped(args.scene);
    if (!target || !prerequisite) return fail(!target ? target.errors() : prerequisite.errors());
    outputs.push_back({path, fmt::format("{}: {}\n", *target, *prerequisite), args.depfile_path.empty() ? "-MD" : "-MF"});
  }
  if (auto errors = write_outputs(outputs, {args.scene}); !errors.empty()) return fail(errors);
  return kSuccess;
}

}  // namespace

void add_build_command(CLI::App& app, int& status) {
  auto args = std::make_shared<BuildArguments>();
  CLI::App* command = app.add_subcommand("build", "Generate, compile, optimise and validate one shader");
  add_scene_argument(*command, args->scene);
  command->add_option("-o,--output", args->output, "SPIR-V output file")->required();
  command->add_option("--glsl", args->glsl, "Also write the generated GLSL here");
  command->add_option("--stage", args->stage,
                      "Which shader: frag (default), vert (the vertex shader that feeds it) or comp (the probe)")
      ->check(CLI::IsMember({"frag", "vert", "comp"}))
      ->capture_default_str();
  command->add_option("--header", args->header, "Also write the C++ header of the run-time values block");
  command->add_option("--reflection", args->reflection,
                      "Also write the module's reflection as JSON: descriptors, values block, stage interface");
  command->add_flag("--MD", args->depfile, "Write a Make depfile to OUTPUT.d (or -MF)");
  command->add_option("--MF", args->depfile_path, "Depfile path (implies -MD)");
  args->flags.add_to(*command);
  command->callback([args, &status] { status = build(*args); });
}

}  // namespace phongc::cli
