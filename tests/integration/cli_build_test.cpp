// phongc build's glslc conventions (stdin, -MT, --embed, --version) and its
// many-scenes form (--out-dir), against single builds byte for byte.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/cli_fixture.h"

namespace {

using namespace phongc::testing_support;
namespace fs = std::filesystem;

class CliBuild : public Cli {
 protected:
  std::string built(const std::string& scene, const std::string& flags) const {
    const fs::path out = dir_ / "single.out";
    auto o = phongc("build " + scene + " " + flags + " " + out.string());
    EXPECT_EQ(o.status, 0) << o.err;
    const std::string bytes = read_file(out);
    fs::remove(out);
    return bytes;
  }
  std::vector<std::string> names_in(const fs::path& dir) const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

TEST_F(CliBuild, StandardInputIsTheSceneDash) {
  const std::string expected = built(example("studio"), "-o");
  auto o = phongc("build - -o - < " + example("studio"));
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.out, expected);
  const fs::path bad = write("bad.json", "{\"camera\": [0, 0, 1], \"material\": {\"diffuse\": -1}}");
  auto unnamed = phongc("build - -o " + (dir_ / "x.spv").string() + " < " + bad.string());
  EXPECT_EQ(unnamed.status, 2);
  EXPECT_EQ(unnamed.err.rfind("<stdin>:1:47: error: /material/diffuse: ", 0), 0u) << unnamed.err;
  auto named = phongc("build - --name studio.json -o " + (dir_ / "x.spv").string() + " < " + bad.string());
  EXPECT_EQ(named.err.rfind("studio.json:1:47: error: /material/diffuse: ", 0), 0u) << named.err;
  EXPECT_FALSE(fs::exists(dir_ / "x.spv"));
  // --name names standard input only.
  auto file = phongc("build " + example("studio") + " --name other.json -o " + (dir_ / "x.spv").string());
  EXPECT_EQ(file.status, 2);
  EXPECT_NE(file.err.find(" [P1313]"), std::string::npos) << file.err;
}

TEST_F(CliBuild, DepfileTargetFromMT) {
  const fs::path spv = dir_ / "s.spv";
  for (const std::string mt : {"-MT", "--MT"}) {
    auto o = phongc("build " + example("studio") + " -o " + spv.string() + " -MD " + mt + " 'shaders/my target.spv'");
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_EQ(read_file(spv.string() + ".d"), "shaders/my\\ target.spv: " + example("studio") + "\n");
  }
  auto stdin_scene = phongc("build - -o " + spv.string() + " -MD < " + example("studio"));
  ASSERT_EQ(stdin_scene.status, 0) << stdin_scene.err;
  EXPECT_EQ(read_file(spv.string() + ".d"), spv.string() + ":\n");  // Standard input is no prerequisite.
}

TEST_F(CliBuild, EmbedWritesTheModuleAsAnArray) {
  const std::string spirv = built(example("studio"), "-o");
  const fs::path header = dir_ / "studio.frag.spv.h";
  ASSERT_EQ(phongc("build " + example("studio") + " -o /dev/null --embed " + header.string()).status, 0);
  const std::string text = read_file(header);
  EXPECT_NE(text.find("#pragma once\n#include <cstdint>\n\ninline constexpr std::uint32_t studio_frag_spv[] = {\n"
                      "    0x07230203, 0x"),
            std::string::npos)
      << text;
  // The words read back are the module, eight a line.
  std::string words;
  std::size_t lines = 0;
  for (std::size_t at = text.find("= {\n") + 4; text.compare(at, 2, "};") != 0; at = text.find('\n', at) + 1) {
    const std::string line = text.substr(at, text.find('\n', at) - at);
    ++lines;
    for (std::size_t w = line.find("0x"); w != std::string::npos; w = line.find("0x", w + 1)) {
      const auto word = static_cast<std::uint32_t>(std::stoul(line.substr(w, 10), nullptr, 16));
      words.append(reinterpret_cast<const char*>(&word), 4);
    }
  }
  EXPECT_EQ(words, spirv);
  EXPECT_EQ(lines, (spirv.size() / 4 + 7) / 8);
  ASSERT_EQ(phongc("build " + example("studio") + " -o /dev/null --embed " + header.string() + " --embed-name kStudio")
                .status,
            0);
  EXPECT_NE(read_file(header).find("std::uint32_t kStudio[] = {"), std::string::npos);
  auto bad = phongc("build " + example("studio") + " -o /dev/null --embed " + header.string() + " --embed-name 9lives");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("error: '9lives' is not an identifier"), std::string::npos) << bad.err;
}

// --embed-namespace: the array inside it (a::b nests), each name checked as
// --embed-name's is, and refused without an embedded header to put it in.
TEST_F(CliBuild, EmbedNamespaceWrapsTheArray) {
  const fs::path header = dir_ / "studio.frag.spv.h";
  ASSERT_EQ(phongc("build " + example("studio") + " -o /dev/null --embed " + header.string() +
                   " --embed-namespace engine::shaders")
                .status,
            0);
  const std::string text = read_file(header);
  EXPECT_NE(text.find("\nnamespace engine::shaders {\n\ninline constexpr std::uint32_t studio_frag_spv[] = {"),
            std::string::npos)
      << text;
  const std::string end = "};\n\n}  // namespace engine::shaders\n";
  EXPECT_EQ(text.substr(text.size() - end.size()), end);
  for (const std::string bad : {"std", "engine::__x", "a::", "::a", "9lives"}) {
    auto o =
        phongc("build " + example("studio") + " -o /dev/null --embed " + header.string() + " --embed-namespace " + bad);
    EXPECT_EQ(o.status, 2) << bad;
    EXPECT_NE(o.err.find(" [P1314]"), std::string::npos) << bad << ": " << o.err;
  }
  auto alone = phongc("build " + example("studio") + " -o /dev/null --embed-namespace engine");
  EXPECT_EQ(alone.status, 2);
  EXPECT_NE(alone.err.find("--embed-namespace names the namespace"), std::string::npos) << alone.err;
  EXPECT_NE(alone.err.find(" [P1316]"), std::string::npos) << alone.err;
  const fs::path out = dir_ / "out";
  ASSERT_EQ(phongc("build " + example("studio") + " --out-dir " + out.string() +
                   " --with-embed --embed-namespace phongc_shaders")
                .status,
            0);
  EXPECT_NE(read_file(out / "studio.frag.spv.h").find("namespace phongc_shaders {"), std::string::npos);
}

TEST_F(CliBuild, VersionNamesTheTools) {
  auto o = phongc("--version");
  EXPECT_EQ(o.status, 0);
  EXPECT_EQ(o.out.rfind("phongc 0.", 0), 0u) << o.out;
  for (const char* tool : {"\nglslang 1", "\nSPIRV-Tools v", "\nVulkan headers 1.3."})
    EXPECT_NE(o.out.find(tool), std::string::npos) << o.out;
}

TEST_F(CliBuild, ManyScenesGiveTheBytesOfSingleBuildsWhateverTheThreads) {
  const std::vector<std::string> scenes = {"studio", "textured", "runtime_studio"};
  std::string list;
  for (const auto& s : scenes) list += example(s) + " ";
  for (const std::string jobs : {"1", "2"}) {
    const fs::path out = dir_ / ("out" + jobs);
    auto o = phongc("build " + list + "--out-dir " + out.string() + " --stage frag --stage vert --stage comp -j " +
                    jobs + " --with-glsl --with-header --with-reflection --with-embed --MD");
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_EQ(o.err, "");
    for (const auto& s : scenes) {
      const std::string base = (out / s).string();
      std::string targets;
      for (const std::string stage : {"frag", "vert", "comp"}) {
        EXPECT_EQ(read_file(base + "." + stage + ".spv"), built(example(s), "--stage " + stage + " -o")) << s;
        EXPECT_EQ(read_file(base + "." + stage + ".glsl"),
                  built(example(s), "--stage " + stage + " -o /dev/null --glsl"));
        EXPECT_EQ(
            read_file(base + "." + stage + ".spv.h"),
            built(example(s), "--stage " + stage + " -o /dev/null --embed-name " + s + "_" + stage + "_spv --embed"));
        EXPECT_EQ(read_file(base + "." + stage + ".reflection.json"),
                  built(example(s), "--stage " + stage + " -o /dev/null --reflection"));
        targets += base + "." + stage + ".spv " + base + "." + stage + ".glsl " + base + "." + stage + ".spv.h " +
                   base + "." + stage + ".reflection.json ";
      }
      EXPECT_EQ(read_file(base + ".values.h"), built(example(s), "-o /dev/null --header"));
      EXPECT_EQ(read_file(base + ".d"), targets + base + ".values.h: " + example(s) + "\n");
    }
    EXPECT_EQ(names_in(out).size(), scenes.size() * 14);
  }
}

TEST_F(CliBuild, ManyScenesDefaultToTheFragmentShader) {
  const fs::path out = dir_ / "out";
  auto o = phongc("build " + example("studio") + " --out-dir " + out.string() + " --stage vert --with-reflection");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(names_in(out), (std::vector<std::string>{"studio.vert.reflection.json", "studio.vert.spv"}));
  EXPECT_EQ(read_file(out / "studio.vert.reflection.json"),
            built(example("studio"), "--stage vert -o /dev/null --reflection"));
  auto plain = phongc("build " + example("studio") + " --out-dir " + out.string());
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_TRUE(fs::exists(out / "studio.frag.spv"));
}

TEST_F(CliBuild, OneBadSceneStopsOnlyItself) {
  const fs::path bad = write("bad.json", "{\"camera\": [0, 0, 1], \"material\": {\"diffuse\": -1}}");
  const fs::path worse = write("worse.json", "{");
  const fs::path out = dir_ / "out";
  auto o = phongc("build " + worse.string() + " " + example("studio") + " " + bad.string() + " --out-dir " +
                  out.string() + " --stage frag --stage vert --with-header -j 2");
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(names_in(out), (std::vector<std::string>{"studio.frag.spv", "studio.values.h", "studio.vert.spv"}));
  // In scene order, each scene's once (both stages refuse it alike).
  const auto first = o.err.find(worse.string() + ":");
  const auto second = o.err.find(bad.string() + ":1:47: error: /material/diffuse: ");
  ASSERT_NE(first, std::string::npos) << o.err;
  ASSERT_NE(second, std::string::npos) << o.err;
  EXPECT_LT(first, second);
  EXPECT_EQ(o.err.find(bad.string() + ":", second + 1), std::string::npos) << o.err;
}

TEST_F(CliBuild, CombinationsThatCannotWorkAreRefusedBeforeAnything) {
  const fs::path out = dir_ / "out";
  const std::string studio = example("studio");
  const std::pair<std::string, std::string> cases[] = {
      {"build " + studio + " " + studio + " --out-dir " + out.string(), "P1309"},
      {"build " + studio + " " + example("textured") + " -o x.spv", "P1310"},
      {"build " + studio + " --stage frag --stage vert -o x.spv", "P1310"},
      {"build " + studio + " -o x.spv --with-glsl", "P1310"},
      {"build " + studio + " -o x.spv -j 2", "P1310"},
      {"build " + studio + " --out-dir " + out.string() + " -o x.spv", "P1311"},
      {"build " + studio + " --out-dir " + out.string() + " --glsl x.glsl", "P1311"},
      {"build " + studio + " --out-dir " + out.string() + " -MF x.d", "P1311"},
      {"build - --out-dir " + out.string(), "P1311"},
      {"build " + studio, "P1312"},
  };
  for (const auto& [args, id] : cases) {
    auto o = phongc(args + " < " + studio);
    EXPECT_EQ(o.status, 2) << args;
    EXPECT_NE(o.err.find(": error: "), std::string::npos) << args << "\n" << o.err;
    EXPECT_NE(o.err.find(" [" + id + "]\n"), std::string::npos) << args << "\n" << o.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  EXPECT_FALSE(fs::exists(dir_ / "x.spv") || fs::exists(fs::current_path() / "x.spv"));
}

// P1401 on the command line: build, run and check print the warning and go
// on (exit 0); -Werror (or --Werror) refuses, writing nothing (exit 2).
TEST_F(CliBuild, AMeaninglessBoundWarnsAndWerrorRefuses) {
  const fs::path sharp = write("sharp.json", R"({"camera": [0, 0, 5], "material": {"specular": 1, "shininess": 10000},
      "directional_lights": [{"direction": [0, 0, -1], "specular": [1, 1, 1]}]})");
  const fs::path spv = dir_ / "sharp.spv";
  // fp16 in half throughout: its bound at shininess 1e4 is 1.74 relative
  // (the default, the specular factor in fp32, bounds it by 0.97).
  const std::string half = "--precision fp16 --mixed none";
  auto warned = phongc("build " + sharp.string() + " " + half + " -o " + spv.string());
  EXPECT_EQ(warned.status, 0) << warned.err;
  EXPECT_NE(warned.err.find("sharp.json:1:1: warning: /precision: the fp16 shader's error bound"), std::string::npos)
      << warned.err;
  EXPECT_TRUE(fs::exists(spv));
  fs::remove(spv);
  for (const std::string werror : {"-Werror", "--Werror"}) {
    auto refused = phongc("build " + sharp.string() + " " + half + " " + werror + " -o " + spv.string());
    EXPECT_EQ(refused.status, 2) << werror;
    EXPECT_NE(refused.err.find("error: /precision: the fp16 shader's error bound"), std::string::npos) << refused.err;
    EXPECT_FALSE(fs::exists(spv));
  }
  // Said once a scene, not once a stage; the vertex shader computes no lighting and is not judged.
  auto many = phongc("build " + sharp.string() + " " + half + " --stage frag --stage vert --stage comp --out-dir " +
                     (dir_ / "many").string());
  EXPECT_EQ(many.status, 0) << many.err;
  const auto first = many.err.find(" [P1401]");
  EXPECT_NE(first, std::string::npos) << many.err;
  EXPECT_EQ(many.err.find(" [P1401]", first + 1), std::string::npos) << many.err;
  auto run = phongc("run " + sharp.string() + " " + half + " -Werror");
  EXPECT_EQ(run.status, 2) << run.err;
  auto check = phongc("check " + sharp.string() + " " + half);
  EXPECT_NE(check.err.find(" [P1401]"), std::string::npos) << check.err;
  auto fp32 = phongc("build " + sharp.string() + " -Werror -o " + spv.string());
  EXPECT_EQ(fp32.status, 0) << fp32.err;
  EXPECT_EQ(fp32.err, "");
}

TEST_F(CliBuild, TheCacheGivesTheSameBytes) {
  const fs::path cache = dir_ / "cache";
  const std::string expected = built(example("studio"), "-o");
  EXPECT_EQ(built(example("studio"), "--cache-dir " + cache.string() + " -o"), expected);
  ASSERT_EQ(std::distance(fs::directory_iterator(cache), {}), 1);
  EXPECT_EQ(built(example("studio"), "--cache-dir " + cache.string() + " -o"), expected);  // A hit.
  auto env =
      phongc("build " + example("textured") + " -o " + (dir_ / "t.spv").string(), "PHONGC_CACHE_DIR=" + cache.string());
  ASSERT_EQ(env.status, 0) << env.err;
  EXPECT_EQ(std::distance(fs::directory_iterator(cache), {}), 2);
  auto off = phongc("build " + example("sun_diffuse") + " --no-cache -o " + (dir_ / "t.spv").string(),
                    "PHONGC_CACHE_DIR=" + cache.string());
  ASSERT_EQ(off.status, 0) << off.err;
  EXPECT_EQ(std::distance(fs::directory_iterator(cache), {}), 2);
}

// --verbose says each miss and hit; an untrusted directory is said always,
// as a warning that is no diagnostic: -Werror does not fail the build, which
// is as asked, only uncached.
TEST_F(CliBuild, TheCacheSaysWhatItDoes) {
  const fs::path cache = dir_ / "cache";
  const std::string flags = " --cache-dir " + cache.string() + " -o " + (dir_ / "s.spv").string();
  auto miss = phongc("build " + example("studio") + " --verbose" + flags);
  ASSERT_EQ(miss.status, 0) << miss.err;
  EXPECT_EQ(miss.err, "phongc: note: cache miss for " + example("studio") + " (frag): no entry\n");
  auto hit = phongc("build " + example("studio") + " -v" + flags);
  EXPECT_EQ(hit.err, "phongc: note: cache hit for " + example("studio") + " (frag)\n");
  EXPECT_EQ(phongc("build " + example("studio") + flags).err, "");  // Quiet without --verbose.
  fs::permissions(cache, fs::perms::others_write, fs::perm_options::add);
  auto untrusted = phongc("build " + example("studio") + " -Werror" + flags);
  EXPECT_EQ(untrusted.status, 0) << untrusted.err;
  EXPECT_EQ(untrusted.err.rfind("phongc: warning: the cache directory " + cache.string() + " is writable by others", 0),
            0u)
      << untrusted.err;
  EXPECT_NE(untrusted.err.find("run `chmod go-w " + cache.string() + "`"), std::string::npos) << untrusted.err;
  EXPECT_EQ(std::count(untrusted.err.begin(), untrusted.err.end(), '\n'), 1);
}

}  // namespace
