// Outputs keep their kind and are all or nothing; the exit status follows
// the diagnostic's kind (docs/command-line.md, "Outputs").
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "support/cli_fixture.h"

namespace {

using namespace phongc::testing_support;
namespace fs = std::filesystem;

class CliOutputs : public Cli {
 protected:
  std::string build(const std::string& outputs) const { return "build " + example("studio") + " " + outputs; }
  std::string valid_spirv() const {
    EXPECT_EQ(phongc(build("-o " + (dir_ / "reference.spv").string())).status, 0);
    return read_file(dir_ / "reference.spv");
  }
};

TEST_F(CliOutputs, DevNullStaysACharacterDevice) {
  auto o = phongc(build("-o /dev/null --glsl /dev/null -MF /dev/null"));
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST_F(CliOutputs, StdoutGetsTheBytes) {
  const std::string expected = valid_spirv();
  auto dash = phongc(build("-o -"));
  EXPECT_EQ(dash.status, 0) << dash.err;
  EXPECT_EQ(dash.out, expected);
  // /dev/stdout is a link to a pipe here: written through, never replaced.
  auto link = phongc(build("-o " + (dir_ / "x.spv").string() + " --glsl /dev/stdout"));
  EXPECT_EQ(link.status, 0) << link.err;
  EXPECT_NE(link.out.find("void main()"), std::string::npos);
  EXPECT_TRUE(fs::is_symlink("/dev/stdout"));
}

TEST_F(CliOutputs, SymlinkKeptAndItsTargetWritten) {
  const std::string expected = valid_spirv();
  std::ofstream(dir_ / "target.spv") << "old";
  fs::create_symlink(dir_ / "target.spv", dir_ / "link.spv");
  auto o = phongc(build("-o " + (dir_ / "link.spv").string()));
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.spv"));
  EXPECT_EQ(read_file(dir_ / "target.spv"), expected);
}

TEST_F(CliOutputs, FifoWrittenNotReplaced) {
  const std::string expected = valid_spirv();
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = read_file(fifo); });
  auto o = phongc(build("-o " + fifo.string()));
  reader.join();
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(received, expected);
  EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST_F(CliOutputs, ADirectoryAmongTheOutputsTouchesNothing) {
  std::ofstream(dir_ / "out.spv") << "old";
  fs::create_directory(dir_ / "somedir");
  for (const std::string flag : {"--glsl", "-MF"}) {
    auto o = phongc(build("-o " + (dir_ / "out.spv").string() + " " + flag + " " + (dir_ / "somedir").string()));
    EXPECT_EQ(o.status, 2) << flag;
    EXPECT_NE(o.err.find(" [P1304]"), std::string::npos) << o.err;
    EXPECT_EQ(read_file(dir_ / "out.spv"), "old") << flag;
  }
  EXPECT_EQ(files_in_dir(), 2u);  // out.spv and somedir: no temporary left.
}

TEST_F(CliOutputs, ThePathGivenTwiceOrTheInputIsRefused) {
  const std::string same = (dir_ / "same.spv").string();
  auto twice = phongc(build("-o " + same + " --glsl " + same));
  EXPECT_EQ(twice.status, 2);
  EXPECT_NE(twice.err.find("error: '" + same + "' is given as -o and as --glsl"), std::string::npos) << twice.err;
  auto header = phongc("build " + example("runtime_studio") + " -o " + (dir_ / "x.spv").string() + " --header " +
                       (dir_ / "v.h").string() + " --reflection " + (dir_ / "v.h").string());
  EXPECT_EQ(header.status, 2) << header.err;
  const fs::path mine = dir_ / "mine.json";
  fs::copy_file(example("studio"), mine);
  auto clobber = phongc("build " + mine.string() + " -o " + mine.string());
  EXPECT_EQ(clobber.status, 2);
  EXPECT_NE(clobber.err.find(" [P1302]"), std::string::npos) << clobber.err;
  EXPECT_EQ(read_file(mine), read_file(example("studio")));
  EXPECT_EQ(files_in_dir(), 1u);
}

// In a batch every output is checked against every input and every other
// output first: the first scene's reflection must not overwrite the second
// scene, whose stem is the first's reflection's name.
TEST_F(CliOutputs, ABatchNeverWritesOverAnotherOfItsInputs) {
  const fs::path a = dir_ / "a.json", second = dir_ / "a.frag.reflection.json";
  fs::copy_file(example("studio"), a);
  fs::copy_file(example("sun_diffuse"), second);
  auto o = phongc("build " + a.string() + " " + second.string() + " --out-dir " + dir_.string() + " --with-reflection");
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find("error: '" + second.string() + "' is an input"), std::string::npos) << o.err;
  EXPECT_EQ(read_file(second), read_file(example("sun_diffuse")));
  EXPECT_EQ(files_in_dir(), 2u);  // Nothing built, nothing written.
}

// chattr +i on the second output: the first, already replaced, is put back.
TEST_F(CliOutputs, AnOutputThatCannotBeReplacedLeavesEveryOldFile) {
  const fs::path spv = dir_ / "o.spv", glsl = dir_ / "o.glsl";
  std::ofstream(spv) << "old spv";
  std::ofstream(glsl) << "old glsl";
  if (std::system(("chattr +i '" + glsl.string() + "' 2> /dev/null").c_str()) != 0)
    GTEST_SKIP() << "chattr +i needs root on ext4";
  auto o = phongc(build("-o " + spv.string() + " --glsl " + glsl.string()));
  EXPECT_EQ(std::system(("chattr -i '" + glsl.string() + "'").c_str()), 0);
  EXPECT_EQ(o.status, 1) << o.err;
  EXPECT_NE(o.err.find("error: cannot write '" + glsl.string() + "'"), std::string::npos) << o.err;
  EXPECT_EQ(read_file(spv), "old spv");
  EXPECT_EQ(read_file(glsl), "old glsl");
  EXPECT_EQ(files_in_dir(), 2u);
}

// A scene or output name cannot forge a line: control characters are
// escaped in text diagnostics and --name's newline stays on one line.
TEST_F(CliOutputs, NamesCannotForgeLines) {
  auto o = phongc("build - --name 'x.json:1:1: error: forged [P0000]\nPASS \x1b[2J' -o " + (dir_ / "o.spv").string() +
                  " < /dev/null");
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.err.find("\nPASS"), std::string::npos);
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  EXPECT_EQ(o.err.find('\x1b'), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("forged [P0000]\\nPASS \\x1B[2J"), std::string::npos) << o.err;
}

// check's lines: a file whose name holds a forged result and summary is
// still one FAIL line, and the only summary is the real one.
TEST_F(CliOutputs, CheckLinesCannotBeForged) {
  const std::string name = "bad.json\nPASS good.json: forged\n1 passed, 0 failed\n";
  std::ofstream(dir_ / name) << "{}";
  auto o = phongc("check --no-render 'bad.json\nPASS good.json: forged\n1 passed, 0 failed\n'");
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_EQ(o.out.find("\nPASS"), std::string::npos) << o.out;
  EXPECT_EQ(o.out.find("\n1 passed"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("FAIL bad.json\\nPASS good.json: forged\\n1 passed, 0 failed\\n: "), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("\n0 passed, 1 failed\n"), std::string::npos) << o.out;
}

TEST_F(CliOutputs, DepfilePathsAreEscapedOrRefused) {
  const fs::path spaced = dir_ / "with space#1$:.spv";
  auto o = phongc(build("-o '" + spaced.string() + "' -MD"));
  ASSERT_EQ(o.status, 0) << o.err;
  std::string escaped;
  for (char c : spaced.string()) {
    if (c == ' ' || c == '#' || c == ':') escaped += '\\';
    if (c == '$') escaped += '$';
    escaped += c;
  }
  EXPECT_EQ(read_file(spaced.string() + ".d"), escaped + ": " + example("studio") + "\n");
  // tests/cli/depfile_roundtrip_test.py tries every character with both tools.
  for (const std::string bad : {"new\nline.spv", "semi;colon.spv", "a=b.spv"}) {
    auto refused = phongc(build("-o '" + (dir_ / bad).string() + "' -MD"));
    EXPECT_EQ(refused.status, 2) << bad;
    EXPECT_NE(refused.err.find(" [P1305]"), std::string::npos) << refused.err;
    EXPECT_FALSE(fs::exists(dir_ / bad));
  }
  // A scene whose name ends in ':': Ninja would read "x\:" as "x\".
  const fs::path colon = dir_ / "scene:";
  fs::copy_file(example("studio"), colon);
  auto refused = phongc("build '" + colon.string() + "' -o " + (dir_ / "c.spv").string() + " -MD");
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find("at the end of a prerequisite"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir_ / "c.spv"));
}

TEST_F(CliOutputs, EveryKindGivesItsExitStatus) {
  // input: 2, a located error with an ID.
  const fs::path bad = write("bad.json", "{\"camera\": [0, 0, 1], \"material\": {\"diffuse\": -1}}");
  auto input = phongc("build " + bad.string() + " -o " + (dir_ / "x.spv").string());
  EXPECT_EQ(input.status, 2);
  EXPECT_NE(input.err.find("bad.json:1:47: error: /material/diffuse: -1 is negative"), std::string::npos) << input.err;
  // output: 1.
  auto output = phongc(build("-o " + (dir_ / "missing" / "x.spv").string()));
  EXPECT_EQ(output.status, 1);
  EXPECT_NE(output.err.find(" [P2001]"), std::string::npos) << output.err;
  // device: 1 (no device matches the name).
  auto device = phongc("check " + example("studio") + " --device no-such-device");
  EXPECT_EQ(device.status, 1);
  EXPECT_NE(device.err.find(" [P3002]"), std::string::npos) << device.err;
  // The command line: 2, and a missing subcommand lists them.
  auto none = phongc("");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find(" [P1301]"), std::string::npos) << none.err;
  EXPECT_NE(none.err.find("build|run|check|explain|diagnostics"), std::string::npos) << none.err;
  auto unknown = phongc("compile x");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("build|run|check|explain|diagnostics"), std::string::npos) << unknown.err;
}

TEST_F(CliOutputs, ValidationWithoutTheLayerIsAnErrorNotASilentRun) {
  auto checked = phongc("check " + example("studio") + " --validation");
  EXPECT_EQ(checked.status, 0) << checked.err;
  EXPECT_NE(checked.out.find("(under VK_LAYER_KHRONOS_validation)"), std::string::npos) << checked.out;
  // The loader searches only VK_LAYER_PATH for explicit layers when it is set.
  auto missing = phongc("check " + example("studio") + " --validation", "VK_LAYER_PATH=" + dir_.string());
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("error: validation needs VK_LAYER_KHRONOS_validation"), std::string::npos) << missing.err;
  EXPECT_EQ(missing.out.find("PASS"), std::string::npos) << missing.out;
  auto environment = phongc("check " + example("studio"), "PHONGC_VALIDATION=1 VK_LAYER_PATH=" + dir_.string());
  EXPECT_EQ(environment.status, 1) << environment.out;
}

TEST_F(CliOutputs, LimitsAreLocatedInputErrors) {
  auto negative = phongc(build("-o x.spv --uber --uber-point -1"));
  EXPECT_EQ(negative.status, 2) << negative.err;
  auto huge = phongc(build("-o " + (dir_ / "x.spv").string() + " --uber --uber-point 100000000"));
  EXPECT_EQ(huge.status, 2) << huge.err;
  // 256 lights fit each list, but both lists' block does not fit Vulkan's
  // minimum maxUniformBufferRange.
  auto block = phongc(build("-o " + (dir_ / "x.spv").string() + " --uber --uber-point 256 --uber-directional 256"));
  EXPECT_EQ(block.status, 2) << block.err;
  EXPECT_NE(block.err.find("error: --uber-point 256 needs a "), std::string::npos) << block.err;
  // The uber-shader's refusal of a scene names the line and column of the list.
  auto fits = phongc(build("-o " + (dir_ / "x.spv").string() + " --uber --uber-point 0"));
  EXPECT_EQ(fits.status, 2);
  EXPECT_NE(fits.err.find(example("studio") + ":"), std::string::npos) << fits.err;
  EXPECT_NE(fits.err.find(": error: /point_lights: "), std::string::npos) << fits.err;
  auto endless = phongc("explain /dev/zero");
  EXPECT_EQ(endless.status, 2);
  EXPECT_NE(endless.err.find("/dev/zero: error: the file is larger than "), std::string::npos) << endless.err;
  EXPECT_EQ(files_in_dir(), 0u);
}

TEST_F(CliOutputs, JsonDiagnosticsForTools) {
  const fs::path bad = write("bad.json", "{\"camera\": [0, 0, 1],\n \"material\": {\"diffuse\": -1}}");
  auto o = phongc("--diagnostics-format json build " + bad.string() + " -o " + (dir_ / "x.spv").string());
  EXPECT_EQ(o.status, 2);
  const auto line = nlohmann::json::parse(o.err.substr(0, o.err.find('\n')));
  EXPECT_EQ(line["file"], bad.string());
  EXPECT_EQ(line["line"], 2);
  EXPECT_EQ(line["column"], 26);
  EXPECT_EQ(line["pointer"], "/material/diffuse");
  EXPECT_EQ(line["code"], "P1104");
  EXPECT_EQ(line["id"], 1104);
  EXPECT_EQ(line["kind"], "input");
  EXPECT_EQ(line["message"], "-1 is negative");
  EXPECT_EQ(line["allowed"], "a number >= 0");
  // After the subcommand too.
  auto after = phongc("build " + bad.string() + " -o " + (dir_ / "x.spv").string() + " --diagnostics-format json");
  EXPECT_EQ(after.err, o.err);
}

}  // namespace
