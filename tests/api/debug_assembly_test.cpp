// -g and -S as glslc means them, through the library (CompileOptions
// debug_info and assembly): -g puts source-level debug information in the
// module and -O keeps it; -S gives the module's assembly, which spirv-as
// turns back into the very module; the cache keeps each apart.
#include <gtest/gtest.h>
#include <phongc/phongc.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "example.h"
#include "spirv/module.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using phongc::CacheSettings;
using phongc::CompileOptions;
using phongc::Compiler;
using phongc::CompileResult;
using phongc::SceneSource;

std::size_t count(const std::vector<std::uint32_t>& spirv, spv::Op opcode) {
  auto module = phongc::spirv::read_module(spirv);
  EXPECT_TRUE(module.ok());
  if (!module) return 0;
  return static_cast<std::size_t>(std::count_if(module->instructions.begin(), module->instructions.end(),
                                                [opcode](const auto& in) { return in.opcode == opcode; }));
}

// OpSource with the GLSL's text: its operands are the language, the version,
// the file's OpString and the source.
bool has_source_text(const std::vector<std::uint32_t>& spirv, const std::string& glsl) {
  auto module = phongc::spirv::read_module(spirv);
  if (!module) return false;
  for (const auto& in : module->instructions)
    if (in.opcode == spv::Op::OpSource && in.operands.size() == 4 && in.string(3) == glsl) return true;
  return false;
}

CompileResult build(CompileOptions options, const Compiler& compiler = Compiler(std::nullopt)) {
  CompileResult r = compiler.build(SceneSource::file(phongc::api_test::example("studio")), options);
  EXPECT_TRUE(r.ok()) << r.diagnostics_text();
  return r;
}

TEST(DebugInfo, DashGPutsSourceLinesAndNamesInTheModuleThroughEveryOptimisation) {
  for (const auto level : {CompileOptions::Optimisation::None, CompileOptions::Optimisation::Performance,
                           CompileOptions::Optimisation::Size}) {
    CompileOptions options;
    options.optimisation = level;
    const CompileResult plain = build(options);
    options.debug_info = true;
    const CompileResult debug = build(options);
    const std::string where = "optimisation " + std::to_string(static_cast<int>(level));
    EXPECT_EQ(count(plain.spirv, spv::Op::OpLine), 0u) << where;
    EXPECT_FALSE(has_source_text(plain.spirv, plain.glsl)) << where;
    EXPECT_GT(count(debug.spirv, spv::Op::OpLine), 0u) << where;
    EXPECT_TRUE(has_source_text(debug.spirv, debug.glsl)) << where;
    EXPECT_EQ(count(debug.spirv, spv::Op::OpString), 1u) << where;  // The source's name.
    EXPECT_GT(count(debug.spirv, spv::Op::OpName), 0u) << where;
  }
}

std::string run(const std::string& command) {
  int status = 0;
  std::string out = phongc::testing_support::run_and_capture(command, status);
  EXPECT_EQ(status, 0) << command;
  return out;
}

// The text without the header's "; Generator:" and "; Bound:" lines, which
// name the tool that wrote the binary and its id bound.
std::string without_generator_and_bound(const std::string& text) {
  std::string out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("; Generator:", 0) != 0 && line.rfind("; Bound:", 0) != 0) out += line + "\n";
  return out;
}

// -S's text is spirv-dis's of the module built without -S, and spirv-as
// assembles it into a module spirv-dis prints the same again: the same
// module, its ids named (%main, %FragColor) as glslc -S names them.
TEST(Assembly, DashSIsTheModulesAssemblyThatSpirvAsReadsBack) {
  if (std::system("command -v spirv-as > /dev/null 2>&1 && command -v spirv-dis > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "spirv-as or spirv-dis is not installed (Debian: apt-get install spirv-tools)";
  for (const bool debug_info : {false, true}) {
    const std::string where = debug_info ? "-g -S" : "-S";
    CompileOptions options;
    options.debug_info = debug_info;
    const CompileResult binary = build(options);
    EXPECT_TRUE(binary.assembly.empty()) << where;
    options.assembly = true;
    const CompileResult text = build(options);
    EXPECT_EQ(text.spirv, binary.spirv) << where;
    ASSERT_NE(text.assembly.find("OpEntryPoint Fragment %main \"main\""), std::string::npos) << text.assembly;

    phongc::testing_support::TempDir dir;
    const fs::path module = dir.path() / "module.spv";
    const fs::path assembly = dir.path() / "module.spvasm";
    const fs::path assembled = dir.path() / "assembled.spv";
    std::ofstream(module, std::ios::binary)
        .write(reinterpret_cast<const char*>(binary.spirv.data()),
               static_cast<std::streamsize>(binary.spirv.size() * sizeof(std::uint32_t)));
    std::ofstream(assembly, std::ios::binary) << text.assembly;
    EXPECT_EQ(text.assembly, run("spirv-dis '" + module.string() + "' -o -")) << where;
    run("spirv-as --preserve-numeric-ids --target-env vulkan1.1 '" + assembly.string() + "' -o '" + assembled.string() +
        "'");
    EXPECT_EQ(without_generator_and_bound(run("spirv-dis '" + assembled.string() + "' -o -")),
              without_generator_and_bound(text.assembly))
        << where;
  }
}

// The cache keys -g and -S apart from a plain build: a hit gives what was asked.
TEST(DebugInfoAndAssembly, TheCacheKeepsThemApart) {
  phongc::testing_support::TempDir dir;
  CacheSettings settings;
  settings.directory = dir.path();
  std::vector<phongc::CacheNote::Kind> notes;  // Builds run on this thread: no lock.
  settings.notes = [&notes](const phongc::CacheNote& note) { notes.push_back(note.kind); };
  const Compiler cached{settings};
  CompileOptions plain;
  CompileOptions debug;
  debug.debug_info = true;
  CompileOptions text;
  text.assembly = true;
  for (int pass = 0; pass < 2; ++pass) {  // The second pass reads every entry the first wrote.
    const CompileResult p = build(plain, cached);
    const CompileResult d = build(debug, cached);
    const CompileResult t = build(text, cached);
    EXPECT_EQ(count(p.spirv, spv::Op::OpLine), 0u) << "pass " << pass;
    EXPECT_GT(count(d.spirv, spv::Op::OpLine), 0u) << "pass " << pass;
    EXPECT_TRUE(p.assembly.empty()) << "pass " << pass;
    EXPECT_TRUE(d.assembly.empty()) << "pass " << pass;
    EXPECT_FALSE(t.assembly.empty()) << "pass " << pass;
    EXPECT_EQ(t.spirv, p.spirv) << "pass " << pass;
    // Three entries, each missed once and then hit: none served for another's options.
    const auto kind = pass == 0 ? phongc::CacheNote::Kind::Miss : phongc::CacheNote::Kind::Hit;
    EXPECT_EQ(std::count(notes.begin(), notes.end(), kind), 3) << "pass " << pass;
    notes.clear();
  }
}

}  // namespace
