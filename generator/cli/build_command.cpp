// phongc build SCENE.json -o OUT.spv [--glsl OUT.glsl] [--stage frag|comp] [-O...] [-MD] [-MF FILE]
#include <fmt/format.h>

#include <memory>

#include "analyse/plan.h"
#include "cli/commands.h"
#include "cli/support.h"
#include "common/atomic_output.h"
#include "emit/values_header.h"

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

// Make's syntax: spaces and '#' escaped, '$' doubled.
std::string make_escaped(const std::string& path) {
  std::string out;
  for (char c : path) {
    if (c == ' ' || c == '#') out += '\\';
    if (c == '$') out += '$';
    out += c;
  }
  return out;
}

int build(const BuildArguments& args) {
  auto scene = load_scene_or_report(args.scene);
  if (!scene) return kInvalidInput;
  auto plan = plan_or_report(*scene, args.flags);
  if (!plan) return kInvalidInput;
  const ShaderStage stage = args.stage == "comp" ? ShaderStage::Compute : ShaderStage::Fragment;
  auto shader = build_shader(*plan, stage, args.flags.options());
  if (!shader) {
    report(shader.errors());
    return status_for(shader.errors());
  }
  std::vector<OutputFile> outputs{{args.output, bytes_of(shader->spirv)}};
  if (!args.glsl.empty()) outputs.push_back({args.glsl, shader->glsl});
  if (!args.header.empty()) outputs.push_back({args.header, emit_values_header(*plan)});
  if (!args.reflection.empty()) outputs.push_back({args.reflection, emit_values_reflection(*plan)});
  if (args.depfile || !args.depfile_path.empty()) {
    // The shader depends on the scene alone: templates are compiled into phongc.
    const std::string path = args.depfile_path.empty() ? args.output + ".d" : args.depfile_path;
    outputs.push_back({path, fmt::format("{}: {}\n", make_escaped(args.output), make_escaped(args.scene))});
  }
  if (auto errors = write_atomically(outputs); !errors.empty()) {
    report(errors);
    return kCheckFailed;
  }
  return kSuccess;
}

}  // namespace

void add_build_command(CLI::App& app, int& status) {
  auto args = std::make_shared<BuildArguments>();
  CLI::App* command = app.add_subcommand("build", "Generate, compile, optimise and validate one shader");
  add_scene_argument(*command, args->scene);
  command->add_option("-o,--output", args->output, "SPIR-V output file")->required();
  command->add_option("--glsl", args->glsl, "Also write the generated GLSL here");
  command->add_option("--stage", args->stage, "Which shader: frag (default) or comp (the probe)")
      ->check(CLI::IsMember({"frag", "comp"}))
      ->capture_default_str();
  command->add_option("--header", args->header, "Also write the C++ header of the run-time values block");
  command->add_option("--reflection", args->reflection, "Also write the run-time values block's layout as JSON");
  command->add_flag("--MD", args->depfile, "Write a Make depfile to OUTPUT.d (or -MF)");
  command->add_option("--MF", args->depfile_path, "Depfile path (implies -MD)");
  args->flags.add_to(*command);
  command->callback([args, &status] { status = build(*args); });
}

}  // namespace phongc::cli
