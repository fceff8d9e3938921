#include "common/atomic_output.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/fs.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <random>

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
  struct stat same_before {
  }, changed_before{};
  ASSERT_EQ(::stat(same.c_str(), &same_before), 0);
  ASSERT_EQ(::stat(changed.c_str(), &changed_before), 0);

  // Same length, other bytes: a size check alone would miss it.
  ASSERT_TRUE(write_outputs({{same, "contents", "-o"}, {changed, "new contents", "--glsl"}}).empty());
  struct stat same_after {
  }, changed_after{};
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

// Sets or clears a file's immutable flag (what chattr +i does): renaming
// over the file then fails, even for root. False where the process or the
// file system cannot (not root, tmpfs before Linux 6.0).
bool set_immutable(const fs::path& p, bool on) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  int flags = 0;
  bool ok = ::ioctl(fd, FS_IOC_GETFLAGS, &flags) == 0;
  flags = on ? flags | FS_IMMUTABLE_FL : flags & ~FS_IMMUTABLE_FL;
  ok = ok && ::ioctl(fd, FS_IOC_SETFLAGS, &flags) == 0;
  ::close(fd);
  return ok;
}

ino_t inode_of(const fs::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? st.st_ino : 0;
}

// The second destination cannot be replaced once the first already is: the
// first is swapped back and a new third removed, so every old file is as it
// was (the same inode: the old file itself, not a copy), and no temporary
// is left.
TEST_F(AtomicOutput, AFailedCommitRestoresEveryOldFile) {
  std::ofstream(dir_ / "a.spv") << "old spv";
  std::ofstream(dir_ / "b.glsl") << "old glsl";
  const ino_t a_before = inode_of(dir_ / "a.spv");
  if (!set_immutable(dir_ / "b.glsl", true)) GTEST_SKIP() << "cannot make a file immutable here (needs root on ext4)";
  const auto errors = write_outputs(
      {{dir_ / "a.spv", "new spv", "-o"}, {dir_ / "b.glsl", "new glsl", "--glsl"}, {dir_ / "c.h", "new", "--header"}});
  set_immutable(dir_ / "b.glsl", false);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].id, diag::CannotWrite::def.id);
  EXPECT_NE(errors[0].message.find("b.glsl"), std::string::npos) << errors[0].message;
  EXPECT_EQ(read(dir_ / "a.spv"), "old spv");
  EXPECT_EQ(inode_of(dir_ / "a.spv"), a_before);
  EXPECT_EQ(read(dir_ / "b.glsl"), "old glsl");
  EXPECT_FALSE(fs::exists(dir_ / "c.h"));
  EXPECT_EQ(entries(), 2u);
}

// A name of NAME_MAX bytes is legal; its temporary's name is shortened, never the user's.
TEST_F(AtomicOutput, ANameOfNameMaxBytesIsWrittenAndReplaced) {
  const fs::path longest = dir_ / (std::string(251, 'n') + ".spv");
  ASSERT_EQ(longest.filename().string().size(), 255u);
  ASSERT_TRUE(write_outputs({{longest, "first", "-o"}}).empty());
  ASSERT_TRUE(write_outputs({{longest, "second", "-o"}}).empty());
  EXPECT_EQ(read(longest), "second");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicOutput, SetuidSetgidAndStickyAreNotKept) {
  std::ofstream(dir_ / "x.spv") << "old";
  ASSERT_EQ(::chmod((dir_ / "x.spv").c_str(), 07755), 0);
  ASSERT_TRUE(write_outputs({{dir_ / "x.spv", "new", "-o"}}).empty());
  struct stat st {};
  ASSERT_EQ(::stat((dir_ / "x.spv").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0755u);
}

// A child process writes two outputs over and over, each round both with
// the same new contents, and is sent SIGTERM at a random moment: it must
// die of it, yet leave both files from one round and no temporary. Without
// the deferral, most kills land while the temporaries are written or synced.
TEST_F(AtomicOutput, AnInterruptNeverSplitsOutputsNorLeavesTemporaries) {
  std::mt19937 random(12345);
  for (int trial = 0; trial < 20; ++trial) {
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(ready[0]);
      ::alarm(30);  // Should the parent fail before its kill, the child still ends.
      defer_interrupts_during_writes();
      [[maybe_unused]] const ssize_t told = ::write(ready[1], "r", 1);
      for (unsigned round = 0;; ++round) {
        const std::string contents = std::to_string(round) + std::string(64 << 10, 'x');
        write_outputs({{dir_ / "a.spv", contents, "-o"}, {dir_ / "b.glsl", contents, "--glsl"}});
      }
    }
    ::close(ready[1]);
    char byte = 0;
    ASSERT_EQ(::read(ready[0], &byte, 1), 1);
    ::close(ready[0]);
    std::this_thread::sleep_for(std::chrono::microseconds(std::uniform_int_distribution(1000, 30000)(random)));
    ASSERT_EQ(::kill(child, SIGTERM), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "trial " << trial << ": status " << status;
    EXPECT_EQ(read(dir_ / "a.spv"), read(dir_ / "b.glsl")) << "trial " << trial;
    EXPECT_LE(entries(), 2u) << "trial " << trial << ": a temporary was left";
  }
}

// A direct output that fails after the regular ones are in place (a full
// device) puts the old regular files back.
TEST_F(AtomicOutput, AFailedDirectWriteRestoresTheRegularFiles) {
  std::ofstream(dir_ / "a.spv") << "old spv";
  const auto errors = write_outputs({{dir_ / "a.spv", "new spv", "-o"}, {"/dev/full", "glsl", "--glsl"}});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].id, diag::CannotWrite::def.id);
  EXPECT_EQ(read(dir_ / "a.spv"), "old spv");
  EXPECT_EQ(entries(), 1u);
}

// Waits up to `limit` for `child` to end; its wait status, or none.
std::optional<int> wait_for(pid_t child, std::chrono::milliseconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  for (int status = 0; std::chrono::steady_clock::now() < until;
       std::this_thread::sleep_for(std::chrono::milliseconds(10)))
    if (::waitpid(child, &status, WNOHANG) == child) return status;
  return std::nullopt;
}

// A child that has put its regular output in place and waits to open a FIFO
// nobody reads: SIGTERM still ends it at once, and the old file is back.
TEST_F(AtomicOutput, AnInterruptWhileAFifoWaitsRestoresTheOldFilesAndEnds) {
  std::ofstream(dir_ / "a.spv") << "old spv";
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::alarm(30);
    defer_interrupts_during_writes();
    write_outputs({{dir_ / "a.spv", "new spv", "-o"}, {fifo, "never read", "--glsl"}});
    ::_exit(0);
  }
  for (int i = 0; i < 500 && read(dir_ / "a.spv") != "new spv"; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(read(dir_ / "a.spv"), "new spv") << "the child never reached the FIFO";
  ASSERT_EQ(::kill(child, SIGTERM), 0);
  const auto status = wait_for(child, std::chrono::seconds(10));
  if (!status) ::kill(child, SIGKILL);
  ASSERT_TRUE(status) << "SIGTERM waited for the FIFO's reader";
  EXPECT_TRUE(WIFSIGNALED(*status) && WTERMSIG(*status) == SIGTERM) << *status;
  EXPECT_EQ(read(dir_ / "a.spv"), "old spv");
  EXPECT_EQ(entries(), 2u);  // a.spv and the FIFO: no temporary.
}

// nohup's SIGHUP (and a background job's SIGINT) stays ignored.
TEST_F(AtomicOutput, AnIgnoredInterruptStaysIgnored) {
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::alarm(30);
    std::signal(SIGHUP, SIG_IGN);
    defer_interrupts_during_writes();
    [[maybe_unused]] const ssize_t told = ::write(ready[1], "r", 1);
    for (;;) ::pause();
  }
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  ::close(ready[0]);
  ::close(ready[1]);
  ASSERT_EQ(::kill(child, SIGHUP), 0);
  EXPECT_FALSE(wait_for(child, std::chrono::milliseconds(300))) << "SIGHUP ended a process that ignored it";
  ASSERT_EQ(::kill(child, SIGTERM), 0);
  const auto status = wait_for(child, std::chrono::seconds(10));
  if (!status) ::kill(child, SIGKILL);
  ASSERT_TRUE(status);
  EXPECT_TRUE(WIFSIGNALED(*status) && WTERMSIG(*status) == SIGTERM) << *status;
}

}  // namespace
}  // namespace phongc
