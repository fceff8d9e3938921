#include "common/atomic_output.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

namespace phongc {
namespace {

namespace fs = std::filesystem;

class AtomicOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("phongc_atomic_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  std::size_t entries() const { return std::distance(fs::directory_iterator(dir_), fs::directory_iterator()); }
  fs::path dir_;
};

TEST_F(AtomicOutput, WritesEveryFileVerbatim) {
  std::string binary("a\0b\xff", 4);
  EXPECT_TRUE(write_atomically({{dir_ / "x.spv", binary}, {dir_ / "x.glsl", "text"}}).empty());
  EXPECT_EQ(read(dir_ / "x.spv"), binary);
  EXPECT_EQ(read(dir_ / "x.glsl"), "text");
  EXPECT_EQ(entries(), 2u);  // No temporary left behind.
}

TEST_F(AtomicOutput, FailureTouchesNoDestinationAndLeavesNoTemporary) {
  std::ofstream(dir_ / "old.spv") << "old";
  auto errors = write_atomically({{dir_ / "old.spv", "new"}, {dir_ / "missing" / "x.glsl", "text"}});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message.find("missing/x.glsl"), std::string::npos) << errors[0].message;
  EXPECT_EQ(read(dir_ / "old.spv"), "old");
  EXPECT_EQ(entries(), 1u);
}

}  // namespace
}  // namespace phongc
