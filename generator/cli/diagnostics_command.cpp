// phongc diagnostics [--markdown | --json]: the table of every diagnostic
// phongc can emit (common/diagnostic_table.h), for docs/command-line.md and for tools.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/support.h"
#include "common/diagnostic.h"

namespace phongc::cli {
namespace {

struct DiagnosticsArguments {
  bool markdown = false;
  bool json = false;
};

// A format string as a reader sees it: each argument shown as "…", braces
// unescaped, newlines as a space, and '|' escaped for a Markdown table.
std::string readable(std::string_view format) {
  std::string out;
  for (std::size_t i = 0; i < format.size(); ++i) {
    const char c = format[i];
    if ((c == '{' || c == '}') && i + 1 < format.size() && format[i + 1] == c) {
      out += c;
      ++i;
    } else if (c == '{') {
      out += "…";
      i = format.find('}', i);
    } else if (c == '\n') {
      out += ' ';
    } else if (c == '|') {
      out += "\\|";
    } else {
      out += c;
    }
  }
  return out;
}

int list(const DiagnosticsArguments& args) {
  if (args.json) {
    for (const auto& d : diagnostic_table())
      fmt::print("{}\n", nlohmann::json{{"code", code(d.id)},
                                        {"id", d.id},
                                        {"kind", std::string(name(d.kind))},
                                        {"exit_status", exit_status(d.kind)},
                                        {"name", std::string(d.name)},
                                        {"format", std::string(d.format)}}
                             .dump());
    return kSuccess;
  }
  if (args.markdown) {
    fmt::print("| code | kind (exit) | name | message |\n| --- | --- | --- | --- |\n");
    for (const auto& d : diagnostic_table())
      fmt::print("| {} | {} ({}) | {} | {} |\n", code(d.id), name(d.kind), exit_status(d.kind), d.name,
                 readable(d.format));
    return kSuccess;
  }
  for (const auto& d : diagnostic_table())
    fmt::print("{} {:<8} {:<24} {}\n", code(d.id), name(d.kind), d.name, readable(d.format));
  return kSuccess;
}

}  // namespace

void add_diagnostics_command(CLI::App& app, int& status) {
  auto args = std::make_shared<DiagnosticsArguments>();
  CLI::App* command = app.add_subcommand("diagnostics", "List every diagnostic phongc can emit: code, kind, message");
  auto* markdown = command->add_flag("--markdown", args->markdown, "As a Markdown table (docs/command-line.md's)");
  command->add_flag("--json", args->json, "One JSON object a line")->excludes(markdown);
  command->callback([args, &status] { status = list(*args); });
}

}  // namespace phongc::cli
