// phongc: Phong-lighting scenes in JSON -> specialised, validated Vulkan shaders.
#include <CLI/CLI.hpp>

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
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    // --help and --version are successes; every other parse error is a usage error.
    return code == 0 ? 0 : phongc::cli::kInvalidInput;
  }
  return status;
}
