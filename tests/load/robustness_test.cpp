// Damaged scenes must give located diagnostics, never a crash or a throw.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "load/load.h"

namespace phongc {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

void expect_located(const std::string& text) {
  Result<Scene> scene = load_scene(text, "s.json");
  if (scene.ok()) return;
  ASSERT_FALSE(scene.errors().empty());
  for (const Diagnostic& d : scene.errors()) {
    EXPECT_GE(d.location.line, 1) << format(d);
    EXPECT_GE(d.location.column, 1) << format(d);
    EXPECT_EQ(format(d).find('\n'), std::string::npos) << format(d);
  }
}

TEST(Robustness, EveryTruncation) {
  std::string text = read(PHONGC_SOURCE_DIR "/examples/studio.json");
  ASSERT_FALSE(text.empty());
  for (std::size_t n = 0; n < text.size(); ++n) expect_located(text.substr(0, n));
}

TEST(Robustness, RandomByteChanges) {
  std::string text = read(PHONGC_SOURCE_DIR "/examples/textured.json");
  ASSERT_FALSE(text.empty());
  const std::string interesting = "{}[],:\"\\-+.eE0123456789tfn \n\r\x80\xFF\xC3";
  std::mt19937 random(12345);
  for (int i = 0; i < 3000; ++i) {
    std::string damaged = text;
    for (int edits = 1 + static_cast<int>(random() % 3); edits > 0; --edits) {
      std::size_t at = random() % damaged.size();
      char c = interesting[random() % interesting.size()];
      switch (random() % 3) {
        case 0: damaged[at] = c; break;
        case 1: damaged.insert(damaged.begin() + static_cast<std::ptrdiff_t>(at), c); break;
        default: damaged.erase(at, 1); break;
      }
    }
    expect_located(damaged);
  }
}

}  // namespace
}  // namespace phongc
