// phongc: Phong-lighting scenes in JSON -> specialised, validated Vulkan shaders.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/support.h"

int main(int argc, char** argv) {
  CLI::App app{"phongc: turns a JSON scene (lights and a Phong material) into Vulkan shaders specialised for it"};
  app.set_version_flag("--version", std::string("phongc ") + PHONGC_VERSION);
  app.require_subcommand(1);
  int status = phongc::cli::kSuccess;
  phongc::cli::add_build_command(app, status);
  phongc::cli::add_run_command(app, status);
  phongc::cli::add_check_command(app, status);
  phongc::cli::add_explain_command(app, status);
  // glslc spells its depfile flags -MD and -MF; CLI11 allows only one letter
  // after a single dash, so they are registered as --MD and --MF.
  std::vector<std::string> storage(argv, argv + argc);
  for (auto& arg : storage)
    if (arg == "-MD" || arg == "-MF") arg = "-" + arg;
  std::vector<char*> args;
  for (auto& arg : storage) args.push_back(arg.data());
  try {
    app.parse(static_cast<int>(args.size()), args.data());
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    // --help and --version are successes; every other parse error is a usage error.
    return code == 0 ? 0 : phongc::cli::kInvalidInput;
  }
  return status;
}
