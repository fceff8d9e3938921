#include "cli/help.h"

#include <fmt/format.h>

#include <regex>
#include <vector>

namespace phongc::cli {
namespace {

// CLI11's type names: "TEXT", "UINT", "FLOAT", with its validators' notes
// after a colon: a set "{a,b}", a map "{->a,s->b}", a range "UINT in [1 - 1024]".
// A name set with type_name("DIR") has no colon and is kept.
bool is_cli11_type(const std::string& name) {
  static const std::regex cli11(R"(^(TEXT|INT|UINT|FLOAT|NUMBER|BOOLEAN)(:.*)?$)");
  return std::regex_match(name, cli11);
}

// The last set of choices CLI11 names ("{performance,size,none}"), as
// "performance|size|none"; empty when there is none or it is a map.
std::string choices(const std::string& type_name) {
  const auto open = type_name.rfind('{');
  const auto close = type_name.rfind('}');
  if (open == std::string::npos || close == std::string::npos || close < open) return {};
  const std::string set = type_name.substr(open + 1, close - open - 1);
  if (set.find("->") != std::string::npos) return {};
  std::string out = set;
  for (char& c : out)
    if (c == ',') c = '|';
  return out;
}

// The name a validator gives the value ("SECONDS" of "FLOAT:SECONDS"); empty without one.
std::string validator_name(const std::string& type_name) {
  static const std::regex named(R"(^[A-Z]+:([A-Z]+)$)");
  std::smatch m;
  if (!std::regex_match(type_name, m, named) || is_cli11_type(m[1].str())) return {};
  return m[1].str();
}

// What the value is: its choices, the name its validator gives it, N for a
// number, FILE for any other text (every text option but those that say
// otherwise with type_name).
std::string metavariable(const CLI::Option& option) {
  const std::string type = option.get_type_name();
  if (!is_cli11_type(type)) return type;
  if (auto listed = choices(type); !listed.empty()) return listed;
  if (auto named = validator_name(type); !named.empty()) return named;
  if (type.rfind("TEXT", 0) == 0) return "FILE";
  return "N";
}

// "1 to 1024" of "UINT:UINT in [1 - 1024]"; empty without a range.
std::string range(const std::string& type_name) {
  static const std::regex in_range(R"(in \[([^ ]+) - ([^\]]+)\])");
  std::smatch m;
  if (!std::regex_search(type_name, m, in_range)) return {};
  return fmt::format("{} to {}", m[1].str(), m[2].str());
}

}  // namespace

HelpFormatter::HelpFormatter() {
  column_width(36);  // "--diagnostics-format text|json" and the like fit before their description.
  label("REQUIRED", "(required)");
}

std::string HelpFormatter::make_option_opts(const CLI::Option* option) const {
  if (!option->get_option_text().empty()) return " " + option->get_option_text();
  if (option->get_type_size() == 0) return {};  // A flag.
  std::string out = " " + metavariable(*option);
  if (option->get_expected_max() == CLI::detail::expected_max_vector_size) out += " ...";
  if (option->get_required() && !option->get_positional()) out += " " + get_label("REQUIRED");
  return out;
}

std::string HelpFormatter::make_option_desc(const CLI::Option* option) const {
  std::vector<std::string> notes;
  if (const std::string r = range(option->get_type_name()); !r.empty()) notes.push_back(r);
  if (option->get_option_text().empty() && !option->get_default_str().empty())
    notes.push_back("default " + option->get_default_str());
  for (const CLI::Option* needed : option->get_needs()) notes.push_back("with " + needed->get_name());
  if (!option->get_envname().empty()) notes.push_back("also " + option->get_envname());
  std::string out = option->get_description();
  if (!notes.empty()) out += fmt::format(" ({})", fmt::join(notes, "; "));
  return out;
}

void use_help_formatter(CLI::App& app) {
  app.formatter(std::make_shared<HelpFormatter>());
  for (CLI::App* command : app.get_subcommands({})) use_help_formatter(*command);
}

}  // namespace phongc::cli
