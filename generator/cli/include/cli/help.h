#pragma once
// `--help` for people. CLI11 prints its own notation after each option
// (`-O TEXT:{->performance,s->size,0->none}:{performance,size,none}=performance`,
// `-j,--jobs UINT:UINT in [1 - 1024]`, `Needs: --embed`); this prints what a
// value is (`--stage frag|vert|comp`, `-j,--jobs N`, `--glsl FILE`) and puts
// the default, the range and what an option needs into its description, in words.
#include <CLI/CLI.hpp>

#include <memory>
#include <string>

namespace phongc::cli {

class HelpFormatter : public CLI::Formatter {
 public:
  HelpFormatter();
  std::string make_option_opts(const CLI::Option* option) const override;
  std::string make_option_desc(const CLI::Option* option) const override;
};

// `app` and every subcommand of it print their help with HelpFormatter.
// Call after every subcommand is added: CLI11 gives each the formatter its
// parent has when it is made.
void use_help_formatter(CLI::App& app);

}  // namespace phongc::cli
