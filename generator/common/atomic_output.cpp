#include "common/atomic_output.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>

namespace phongc {
namespace {

namespace fs = std::filesystem;

enum class Kind { Regular, Direct };

// Where one output goes once links are resolved, and how it is written.
struct Destination {
  const OutputFile* file = nullptr;
  fs::path target;  // The path written: the link's target for a symlink.
  Kind kind = Kind::Regular;
  std::optional<mode_t> mode;  // An existing regular file's permission bits (never setuid, setgid or sticky).
  uid_t owner = 0;             // Its owner and group, kept where the process may.
  gid_t group = 0;
  // Identity, to find a path given twice or an input: the device and inode
  // of what exists, else the target's absolute, normalised path.
  std::optional<std::pair<dev_t, ino_t>> inode;
  std::string absolute;
  bool stdout_stream = false;
  bool character_device = false;
};

std::string role_of(const OutputFile& f) { return f.role.empty() ? std::string("an output") : f.role; }

Diagnostic cannot_write(const fs::path& path, int error) {
  return make<diag::CannotWrite>(path.string(), std::strerror(error)).in(path.string());
}

// Resolves `file` to where it will be written, or says why it cannot be.
std::optional<Diagnostic> resolve(const OutputFile& file, Destination& d) {
  d.file = &file;
  if (file.path == "-") {
    d.kind = Kind::Direct;
    d.stdout_stream = true;
    return std::nullopt;
  }
  std::error_code ec;
  struct stat st {};
  if (::stat(file.path.c_str(), &st) != 0) {
    if (errno != ENOENT) return cannot_write(file.path, errno);
    // A new file, or a dangling symlink whose target is to be created.
    fs::path target = file.path;
    if (fs::is_symlink(file.path, ec)) target = file.path.parent_path() / fs::read_symlink(file.path, ec);
    d.target = fs::weakly_canonical(fs::absolute(target, ec), ec);
    if (ec) return cannot_write(file.path, ec.value());
    d.absolute = d.target.string();
    // Its directory must exist (checked again, for good, by the temporary file).
    struct stat parent {};
    if (::stat(d.target.parent_path().c_str(), &parent) != 0) return cannot_write(file.path, errno);
    if (!S_ISDIR(parent.st_mode)) return cannot_write(file.path, ENOTDIR);
    return std::nullopt;
  }
  d.inode = std::pair{st.st_dev, st.st_ino};
  d.target = file.path;
  if (S_ISDIR(st.st_mode)) return make<diag::OutputIsDirectory>(file.path.string()).in(file.path.string());
  if (S_ISREG(st.st_mode)) {
    // A symlink's target is what is replaced, so the link stays.
    d.target = fs::canonical(file.path, ec);
    if (ec) return cannot_write(file.path, ec.value());
    d.mode = st.st_mode & 0777;
    d.owner = st.st_uid;
    d.group = st.st_gid;
    return std::nullopt;
  }
  if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
    // Written through the path as given: /dev/stdout resolves to a pipe or
    // terminal that has no path of its own.
    d.kind = Kind::Direct;
    d.character_device = S_ISCHR(st.st_mode);
    return std::nullopt;
  }
  return make<diag::UnsupportedOutputKind>(file.path.string(), S_ISBLK(st.st_mode) ? "a block device" : "a socket")
      .in(file.path.string());
}

bool same(const Destination& a, const Destination& b) {
  if (a.stdout_stream || b.stdout_stream) return a.stdout_stream && b.stdout_stream;
  if (a.inode && b.inode) return *a.inode == *b.inode;
  return !a.inode && !b.inode && a.absolute == b.absolute;
}

bool write_all(int fd, const std::string& contents) {
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  return true;
}

// Whether the existing regular file `d` already holds exactly its new
// contents: then it is left alone, timestamp and all, so a build step whose
// output did not change makes nothing downstream of it rebuild.
bool unchanged(const Destination& d) {
  if (!d.mode) return false;  // A new file.
  // O_NONBLOCK: a FIFO swapped in since the check must not hang the read.
  const int fd = ::open(d.target.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return false;
  struct stat st {};
  bool same =
      ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && static_cast<std::size_t>(st.st_size) == d.file->contents.size();
  char buffer[1 << 16];
  for (std::size_t at = 0; same && at < d.file->contents.size();) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    const auto got = static_cast<std::size_t>(std::max<ssize_t>(n, 0));
    same = n > 0 && d.file->contents.compare(at, got, buffer, got) == 0;
    at += got;
  }
  ::close(fd);
  return same;
}

// The umask, read once: umask() can only be read by setting it, and a file
// another thread created meanwhile would get the mode of the moment.
mode_t process_umask() {
  static const mode_t mask = [] {
    const mode_t m = ::umask(0);
    ::umask(m);
    return m;
  }();
  return mask;
}

// A unique, hidden name beside `target` (same directory, so a rename cannot
// cross a file system) that fits the directory's NAME_MAX whatever the
// target's own length: the target's name is shortened in it, never refused.
std::string temporary_pattern(const fs::path& target) {
  constexpr std::string_view kSuffix = ".phongc-XXXXXX";
  long name_max = ::pathconf(target.parent_path().empty() ? "." : target.parent_path().c_str(), _PC_NAME_MAX);
  if (name_max <= 0) name_max = 255;
  std::string name = target.filename().string();
  // One byte more is kept free for a backup's "~" (put_in_place).
  const std::size_t room = static_cast<std::size_t>(name_max) - 2 - kSuffix.size();
  if (name.size() > room) name.resize(room);
  return (target.parent_path() / ("." + name + std::string(kSuffix))).string();
}

// Creates a temporary file beside the target holding the contents, with the
// old file's permission bits, owner and group (a new one honours the umask).
std::optional<Diagnostic> write_temporary(const Destination& d, std::string& temporary) {
  std::string pattern = temporary_pattern(d.target);
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) return cannot_write(d.file->path, errno);
  if (!write_all(fd, d.file->contents) || ::fsync(fd) != 0) {
    const int error = errno;
    ::close(fd);
    ::unlink(pattern.c_str());
    return cannot_write(d.file->path, error);
  }
  mode_t mode = 0;
  if (d.mode) {
    mode = *d.mode;
    // Best effort: only root may give a file away (a user may still keep
    // the group), and failing costs only the old owner.
    if (::fchown(fd, d.owner, d.group) != 0) {
      [[maybe_unused]] const int group_only = ::fchown(fd, static_cast<uid_t>(-1), d.group);
    }
  } else {
    mode = 0666 & ~process_umask();
  }
  if (::fchmod(fd, mode) != 0 || ::close(fd) != 0) {
    const int error = errno;
    ::unlink(pattern.c_str());
    return cannot_write(d.file->path, error);
  }
  temporary = std::move(pattern);
  return std::nullopt;
}

std::optional<Diagnostic> write_direct(const Destination& d) {
  if (d.stdout_stream) {
    if (std::fwrite(d.file->contents.data(), 1, d.file->contents.size(), stdout) != d.file->contents.size() ||
        std::fflush(stdout) != 0)
      return make<diag::CannotWrite>("-", std::strerror(errno));
    return std::nullopt;
  }
  // No O_CREAT: the device or FIFO exists (it was stat'ed); O_TRUNC means nothing to either.
  const int fd = ::open(d.target.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return cannot_write(d.file->path, errno);
  const bool ok = write_all(fd, d.file->contents);
  const int error = errno;
  if (::close(fd) != 0 || !ok) return cannot_write(d.file->path, ok ? errno : error);
  return std::nullopt;
}

std::mutex& writes_in_progress() {
  static std::mutex m;
  return m;
}

// A regular file's new contents, staged in a temporary file, and what its
// commit did, so that it can be undone.
struct Staged {
  const Destination* destination;
  std::string temporary;
  enum class Done { Nothing, Exchanged, Created, Replaced } done = Done::Nothing;
  std::string backup;  // Replaced: the old file, hard-linked or renamed aside.
};

bool unsupported(int error) { return error == EINVAL || error == ENOSYS || error == EOPNOTSUPP; }

// Puts one staged file in place, keeping the old one to restore: swapped
// with the temporary in one step (RENAME_EXCHANGE); where the file system
// cannot swap, hard-linked to a backup name first (the destination never
// goes missing); where it has no hard links either (vfat), renamed to the
// backup name (then it is missing for a moment). A new file is created only
// if nothing took its name meanwhile (RENAME_NOREPLACE).
std::optional<int> put_in_place(Staged& s) {
  const char* target = s.destination->target.c_str();
  if (!s.destination->mode) {
    int r = ::renameat2(AT_FDCWD, s.temporary.c_str(), AT_FDCWD, target, RENAME_NOREPLACE);
    if (r != 0 && unsupported(errno)) r = ::rename(s.temporary.c_str(), target);
    if (r != 0) return errno;
    s.done = Staged::Done::Created;
    return std::nullopt;
  }
  if (::renameat2(AT_FDCWD, s.temporary.c_str(), AT_FDCWD, target, RENAME_EXCHANGE) == 0) {
    s.done = Staged::Done::Exchanged;  // The temporary now holds the old file.
    return std::nullopt;
  }
  if (!unsupported(errno)) return errno;
  s.backup = s.temporary + "~";
  if (::link(target, s.backup.c_str()) != 0 && ::rename(target, s.backup.c_str()) != 0) {
    const int error = errno;
    s.backup.clear();
    return error;
  }
  if (::rename(s.temporary.c_str(), target) != 0) {
    const int error = errno;
    ::rename(s.backup.c_str(), target);  // Back, if it was renamed rather than linked.
    return error;
  }
  s.done = Staged::Done::Replaced;
  return std::nullopt;
}

// Undoes put_in_place, so the destination holds its old file again.
void restore(const Staged& s) {
  const char* target = s.destination->target.c_str();
  switch (s.done) {
    case Staged::Done::Exchanged: ::renameat2(AT_FDCWD, s.temporary.c_str(), AT_FDCWD, target, RENAME_EXCHANGE); break;
    case Staged::Done::Created: ::unlink(target); break;
    case Staged::Done::Replaced: ::rename(s.backup.c_str(), target); break;
    case Staged::Done::Nothing: break;
  }
}

// Every staged file back as it was, in reverse order.
void restore_all(const std::vector<Staged>& staged) {
  for (auto it = staged.rbegin(); it != staged.rend(); ++it) restore(*it);
}

// Every staged file in place, or (when one cannot be) none: those already
// done are restored.
std::optional<Diagnostic> put_all_in_place(std::vector<Staged>& staged) {
  for (auto& s : staged)
    if (auto error = put_in_place(s)) {
      restore_all(staged);
      return cannot_write(s.destination->file->path, *error);
    }
  return std::nullopt;
}

// Removes what staging left: the temporaries (after an exchange, the old
// files) and the backups.
void discard(const std::vector<Staged>& staged) {
  for (const auto& s : staged) {
    ::unlink(s.temporary.c_str());
    if (!s.backup.empty()) ::unlink(s.backup.c_str());
  }
}

// What the interrupt thread must undo if a signal comes while direct outputs
// are written (the regular ones already in place), one entry for each
// write_outputs there: guarded by writes_in_progress().
std::vector<const std::vector<Staged>*>& staged_in_place() {
  static std::vector<const std::vector<Staged>*> in_place;
  return in_place;
}

// 1. Resolves and checks every destination, touching none.
std::vector<Diagnostic> check_destinations(const std::vector<OutputFile>& files, const std::vector<fs::path>& inputs,
                                           std::vector<Destination>& destinations) {
  destinations.assign(files.size(), Destination{});
  std::vector<Diagnostic> errors;
  for (std::size_t i = 0; i < files.size(); ++i)
    if (auto error = resolve(files[i], destinations[i])) errors.push_back(std::move(*error));
  if (!errors.empty()) return errors;
  for (const auto& input : inputs) {
    struct stat st {};
    if (::stat(input.c_str(), &st) != 0) continue;  // Not a file (stdin): nothing to overwrite.
    for (const auto& d : destinations)
      if (d.inode && *d.inode == std::pair{st.st_dev, st.st_ino})
        errors.push_back(make<diag::OutputIsInput>(d.file->path.string()).in(d.file->path.string()));
  }
  for (std::size_t i = 0; i < destinations.size(); ++i)
    for (std::size_t j = i + 1; j < destinations.size(); ++j)
      // /dev/null may take several outputs: each write goes nowhere, in order.
      if (same(destinations[i], destinations[j]) && !destinations[i].character_device)
        errors.push_back(make<diag::OutputTwice>(files[j].path.string(), role_of(files[i]), role_of(files[j]))
                             .in(files[j].path.string()));
  return errors;
}

}  // namespace

void defer_interrupts_during_writes() {
  sigset_t interrupts;
  ::sigemptyset(&interrupts);
  for (int signal : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) {
    // One the process was started ignoring (nohup, a background job) stays
    // ignored: blocked, it would be queued for sigwait instead.
    struct sigaction current {};
    if (::sigaction(signal, nullptr, &current) == 0 && current.sa_handler == SIG_IGN) continue;
    ::sigaddset(&interrupts, signal);
  }
  // Blocked here, so in every thread started after this: only sigwait takes them.
  ::pthread_sigmask(SIG_BLOCK, &interrupts, nullptr);
  std::thread([interrupts] {
    int signal = 0;
    while (::sigwait(&interrupts, &signal) != 0) {
    }
    writes_in_progress().lock();  // Never released: the process ends with the signal.
    for (const auto* staged : staged_in_place()) {
      restore_all(*staged);
      discard(*staged);
    }
    std::signal(signal, SIG_DFL);
    sigset_t one;
    ::sigemptyset(&one);
    ::sigaddset(&one, signal);
    ::pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
    ::raise(signal);
    ::_exit(128 + signal);  // Only if the default action did not end it (SIGQUIT's core may be off).
  }).detach();
}

std::vector<Diagnostic> check_outputs(const std::vector<OutputFile>& files, const std::vector<fs::path>& inputs) {
  std::vector<Destination> destinations;
  return check_destinations(files, inputs, destinations);
}

std::vector<Diagnostic> write_outputs(const std::vector<OutputFile>& files, const std::vector<fs::path>& inputs) {
  std::vector<Destination> destinations;
  if (auto errors = check_destinations(files, inputs, destinations); !errors.empty()) return errors;

  // 2. Regular files through temporaries, put in place once all are
  // written; a deferred interrupt waits until they are, or are restored.
  std::unique_lock writing(writes_in_progress());
  std::vector<Staged> staged;
  for (const auto& d : destinations) {
    if (d.kind != Kind::Regular || unchanged(d)) continue;
    std::string temporary;
    if (auto error = write_temporary(d, temporary)) {
      discard(staged);
      return {std::move(*error)};
    }
    staged.push_back({&d, std::move(temporary), Staged::Done::Nothing, {}});
  }
  if (auto error = put_all_in_place(staged)) {
    discard(staged);
    return {std::move(*error)};
  }

  // 3. Devices, FIFOs and stdout last, in the order given, without the
  // lock: opening a FIFO waits for its reader, and an interrupt must not
  // wait with it. Should one fail, or an interrupt come meanwhile, the
  // regular files are restored: the old ones are kept until then.
  staged_in_place().push_back(&staged);
  writing.unlock();
  std::optional<Diagnostic> failure;
  for (const auto& d : destinations)
    if (d.kind == Kind::Direct && !failure) failure = write_direct(d);
  writing.lock();
  std::erase(staged_in_place(), &staged);
  if (failure) restore_all(staged);
  discard(staged);
  if (failure) return {std::move(*failure)};
  return {};
}

}  // namespace phongc
