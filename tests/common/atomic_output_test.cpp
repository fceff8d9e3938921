#include "common/atomic_output.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include "support/temp_dir.h"

namespace phongc {
namespace {

namespace fs = std::filesystem;

class AtomicOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    temp_.emplace();
    dir_ = temp_->path();
  }
  void TearDown() override { temp_.reset(); }
  static std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  std::size_t entries() const { return std::distance(fs::directory_iterator(dir_), fs::directory_iterator()); }
  std::optional<testing_support::TempDir> temp_;
  fs::path dir_;
};

TEST_F(AtomicOutput, WritesEveryFileVerbatim) {
  std::string binary("a\0b\xff", 4);
  EXPECT_TRUE(write_outputs({{dir_ / "x.spv", binary, "-o"}, {dir_ / "x.glsl", "text", "--glsl"}}).empty());
  EXPECT_EQ(read(dir_ / "x.spv"), binary);
  EXPECT_EQ(read(dir_ / "x.glsl"), "text");
  EXPECT_EQ(entries(), 2u);  // No temporary left behind.
}

TEST_F(AtomicOutput, FailureTouchesNoDestinationAndLeavesNoTemporary) {
  std::ofstream(dir_ / "old.spv") << "old";
  auto errors = write_outputs({{dir_ / "old.spv", "new", "-o"}, {dir_ / "missing" / "x.glsl", "text", "--glsl"}});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message.find("missing/x.glsl"), std::string::npos) << errors[0].message;
  EXPECT_EQ(read(dir_ / "old.spv"), "old");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicOutput, SymlinkStaysALinkAndItsTargetIsReplaced) {
  std::ofstream(dir_ / "target.spv") << "old";
  fs::create_symlink("target.spv", dir_ / "link.spv");
  EXPECT_TRUE(write_outputs({{dir_ / "link.spv", "new", "-o"}}).empty());
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.spv"));
  EXPECT_EQ(read(dir_ / "target.spv"), "new");
  EXPECT_EQ(entries(), 2u);
}

TEST_F(AtomicOutput, DanglingSymlinkCreatesItsTarget) {
  fs::create_symlink("made.spv", dir_ / "link.spv");
  EXPECT_TRUE(write_outputs({{dir_ / "link.spv", "new", "-o"}}).empty());
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.spv"));
  EXPECT_EQ(read(dir_ / "made.spv"), "new");
}

TEST_F(AtomicOutput, ExistingFileKeepsItsMode) {
  std::ofstream(dir_ / "x.spv") << "old";
  fs::permissions(dir_ / "x.spv", fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_TRUE(write_outputs({{dir_ / "x.spv", "new", "-o"}}).empty());
  EXPECT_EQ(fs::status(dir_ / "x.spv").permissions(),
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST_F(AtomicOutput, CharacterDeviceStaysADevice) {
  // Two outputs may share /dev/null: each write goes nowhere.
  EXPECT_TRUE(write_outputs({{"/dev/null", "spirv", "-o"}, {"/dev/null", "glsl", "--glsl"}}).empty());
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST_F(AtomicOutput, FifoIsWrittenNotReplaced) {
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = read(fifo); });
  EXPECT_TRUE(write_outputs({{fifo, "through the pipe", "-o"}}).empty());
  reader.join();
  EXPECT_EQ(received, "through the pipe");
  EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST_F(AtomicOutput, DashIsStandardOutput) {
  ::testing::internal::CaptureStdout();
  const auto errors = write_outputs({{"-", std::string("a\0b", 3), "-o"}});
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), std::string("a\0b", 3));
  EXPECT_TRUE(errors.empty());
}

TEST_F(AtomicOutput, DirectoryIsRefusedBeforeAnythingIsWritten) {
  std::ofstream(dir_ / "old.spv") << "old";
  fs::create_directory(dir_ / "somedir");
  auto errors = write_outputs({{dir_ / "old.spv", "new", "-o"}, {dir_ / "somedir", "text", "--glsl"}});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].id, diag::OutputIsDirectory::def.id);
  EXPECT_EQ(errors[0].kind, DiagnosticKind::Input);
  EXPECT_EQ(read(dir_ / "old.spv"), "old");
  EXPECT_EQ(entries(), 2u);
}

TEST_F(AtomicOutput, SamePathTwiceIsRefusedAfterResolvingLinks) {
  fs::create_symlink("same.spv", dir_ / "alias.spv");
  auto errors = write_outputs({{dir_ / "same.spv", "a", "-o"}, {dir_ / "alias.spv", "b", "--glsl"}});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].id, diag::OutputTwice::def.id);
  EXPECT_NE(errors[0].message.find("-o and as --glsl"), std::string::npos) << errors[0].message;
  EXPECT_FALSE(fs::exists(dir_ / "same.spv"));
  errors = write_outputs({{dir_ / "x", "a", "-o"}, {dir_ / "." / "x", "b", "--glsl"}});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_FALSE(fs::exists(dir_ / "x"));
}

TEST_F(AtomicOutput, AnInputIsNeverAnOutput) {
  std::ofstream(dir_ / "mine.json") << "{}";
  auto errors = write_outputs({{dir_ / "mine.json", "spirv", "-o"}}, {dir_ / "mine.json"});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].id, diag::OutputIsInput::def.id);
  EXPECT_EQ(read(dir_ / "mine.json"), "{}");
}

// Write-if-changed: an output whose bytes are already there keeps its
// inode and timestamp, so nothing downstream of it rebuilds; one that
// changed is still replaced through a rename (a new inode), never in place.
TEST_F(AtomicOutput, UnchangedFileIsLeftUntouchedChangedOneReplaced) {
  const fs::path same = dir_ / "same.h", changed = dir_ / "changed.h";
  ASSERT_TRUE(write_outputs({{same, "contents", "-o"}, {changed, "old contents", "--glsl"}}).empty());
  const struct timespec long_ago[2] = {{1000000000, 0}, {1000000000, 0}};
  ASSERT_EQ(::utimensat(AT_FDCWD, same.c_str(), long_ago, 0), 0);
  ASSERT_EQ(::utimensat(AT_FDCWD, changed.c_str(), long_ago, 0), 0);
  struct stat same_before {}, changed_before {};
  ASSERT_EQ(::stat(same.c_str(), &same_before), 0);
  ASSERT_EQ(::stat(changed.c_str(), &changed_before), 0);

  // Same length, other bytes: a size check alone would miss it.
  ASSERT_TRUE(write_outputs({{same, "contents", "-o"}, {changed, "new contents", "--glsl"}}).empty());
  struct stat same_after {}, changed_after {};
  ASSERT_EQ(::stat(same.c_str(), &same_after), 0);
  ASSERT_EQ(::stat(changed.c_str(), &changed_after), 0);
  EXPECT_EQ(same_after.st_mtim.tv_sec, 1000000000);
  EXPECT_EQ(same_after.st_ino, same_before.st_ino);
  EXPECT_EQ(read(changed), "new contents");
  EXPECT_NE(changed_after.st_mtim.tv_sec, 1000000000);
  EXPECT_NE(changed_after.st_ino, changed_before.st_ino);  // Renamed into place.
  EXPECT_EQ(entries(), 2u);
}

TEST_F(AtomicOutput, AFileThatIsAPrefixOrLongerIsReplaced) {
  const fs::path f = dir_ / "f";
  for (const std::string contents : {"abc", "abcdef", "abc", ""}) {
    ASSERT_TRUE(write_outputs({{f, contents, "-o"}}).empty());
    EXPECT_EQ(read(f), contents);
  }
}

}  // namespace
}  // namespace phongc
