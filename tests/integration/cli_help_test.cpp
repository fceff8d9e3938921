// `phongc --help` and each command's: written for people. No CLI11 notation
// (TEXT:{...}, UINT in [..], =default, Needs:), a value named by what it is
// (its choices, N, FILE, DIR, NAME), and every option described.
#include <gtest/gtest.h>

#include <cstdio>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.h"

namespace {

std::string help_of(const std::string& arguments) {
  const std::string command = std::string("'") + PHONGC_BINARY + "' " + arguments + " --help 2>&1";
  int status = 0;
  std::string out = phongc::testing_support::run_and_capture(command, status);
  EXPECT_EQ(status, 0) << command;
  return out;
}

const std::vector<std::string> kCommands{"", "build", "run", "check", "explain", "diagnostics", "render"};

// The option lines of a help text ("  -o,--output FILE   SPIR-V output file"),
// each with the line after it where the description wrapped below.
std::vector<std::pair<std::string, std::string>> option_lines(const std::string& help) {
  std::vector<std::string> lines;
  std::istringstream in(help);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].rfind("  -", 0) == 0) out.push_back({lines[i], i + 1 < lines.size() ? lines[i + 1] : ""});
  return out;
}

// The option column of an option line: up to the gap before its description.
std::string option_column(const std::string& line) {
  const auto gap = line.find("  ", 2);
  return line.substr(0, gap);
}

TEST(Help, HasNoCli11Notation) {
  // Anywhere: CLI11's sets, maps and labels. In the option column: its type
  // names and "=default".
  static const std::regex anywhere(R"(:\{|\{->|Needs:|Excludes:|REQUIRED|\b(TEXT|UINT|FLOAT):)");
  static const std::regex in_column(R"(\b(TEXT|UINT|INT|FLOAT)\b|=)");
  for (const auto& command : kCommands) {
    const std::string help = help_of(command);
    std::smatch m;
    EXPECT_FALSE(std::regex_search(help, m, anywhere)) << "phongc " << command << " --help: " << m.str() << "\n"
                                                       << help;
    for (const auto& [line, next] : option_lines(help)) {
      const std::string column = option_column(line);
      EXPECT_FALSE(std::regex_search(column, m, in_column)) << "phongc " << command << ": " << line;
    }
  }
}

TEST(Help, DescribesEveryOption) {
  // The description follows the option after two spaces or more, or on the next line, indented.
  static const std::regex described(R"(^  -\S+( \S+)*  +\S.*$)");
  static const std::regex continued(R"(^ {20,}\S.*$)");
  for (const auto& command : kCommands) {
    const auto options = option_lines(help_of(command));
    EXPECT_GT(options.size(), 1u) << command;
    for (const auto& [line, next] : options)
      EXPECT_TRUE(std::regex_match(line, described) || std::regex_match(next, continued))
          << "phongc " << command << ": " << line;
  }
}

TEST(Help, NamesValuesAsWhatTheyAre) {
  const std::string build = help_of("build");
  for (const char* expected : {"-O [s|0]", "--stage frag|vert|comp", "-o,--output FILE", "--out-dir DIR", "-j,--jobs N",
                               "--target-env vulkan1.0|vulkan1.1|vulkan1.2|vulkan1.3", "(default vulkan1.1)",
                               "(1 to 1024)", "--embed-name NAME", "(with --embed)", "-g ", "-S "})
    EXPECT_NE(build.find(expected), std::string::npos) << expected << " is not in\n" << build;
}

}  // namespace
