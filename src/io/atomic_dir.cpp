#include "climbcover/io/atomic_dir.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <stdio.h>  // renameat2
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <vector>

#include "climbcover/core/error.hpp"

namespace fs = std::filesystem;

namespace climbcover::io {
namespace {
std::atomic<int> counter{0};

fs::path siblingTemp(const fs::path& target, const char* what) {
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  return parent / ("." + target.filename().string() + "." + what + "-" + std::to_string(::getpid()) + "-" +
                   std::to_string(counter++));
}

// Leftovers of a run killed (SIGKILL, power loss) while writing `target`:
// `.<name>.tmp-<pid>-<n>` (a half-written folder or file, or after an
// exchange the previous one), `.<name>.probe-<pid>-<n>` and `.<name>.old-<pid>-<n>` (the previous
// folder moved aside, see commit's fallback). Those of a process that no
// longer exists are removed; an `old` one is put back first when the
// target is missing, because then it is the only complete copy. Entries of
// live processes (another climbcover writing the same target) are left.
void cleanStale(const fs::path& target) {
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = "." + target.filename().string() + ".";
  std::error_code ec;
  std::vector<fs::path> tmp, old;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    if (n.rfind(prefix, 0) != 0) continue;
    const std::string rest = n.substr(prefix.size());  // "tmp-<pid>-<n>" or "old-<pid>-<n>"
    // A `probe-` folder is checkWritable's, left only by a kill between its
    // mkdir and rmdir: empty, removed like a half-written one.
    const bool is_probe = rest.rfind("probe-", 0) == 0;
    const bool is_tmp = is_probe || rest.rfind("tmp-", 0) == 0, is_old = rest.rfind("old-", 0) == 0;
    if (!is_tmp && !is_old) continue;
    char* end_pid = nullptr;
    const long pid = std::strtol(rest.c_str() + (is_probe ? 6 : 4), &end_pid, 10);
    if (pid <= 0 || *end_pid != '-' || pid == ::getpid()) continue;
    if (::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to judge)
    (is_tmp ? tmp : old).push_back(it->path());
  }
  std::sort(old.begin(), old.end());
  for (const fs::path& p : old) {
    if (!fs::exists(target, ec)) fs::rename(p, target, ec);
    if (fs::exists(p, ec)) fs::remove_all(p, ec);
  }
  for (const fs::path& p : tmp) fs::remove_all(p, ec);
}

bool isKindFile(const FolderKind& kind, const std::string& name) {
  return std::find(kind.files.begin(), kind.files.end(), name) != kind.files.end();
}

// Existing::update: everything in `from` but kind.files, into the new
// folder. Regular files are hard-linked (their names returned): the same
// inode, so nothing is copied and nothing new needs syncing; the new folder
// holds exactly the bytes the old one held, as durable as they were there
// (climbcover synced them when it wrote them), and the old folder, deleted
// after the exchange, takes no data with it. Before issue 15 these were
// copies, and commit made each copy durable again: for `track`, 2.6 MB of
// plan files written and waited for (docs/performance.md, "Writes"). A
// writer that edits the old file in place before the commit changes the
// new one too; an editor that saves by rename does not. Folders, symbolic
// links and filesystems without hard links are copied (and synced).
std::vector<std::string> carryOver(const fs::path& from, const fs::path& to, const FolderKind& kind) {
  std::vector<std::string> linked;
  std::error_code ec;
  for (fs::directory_iterator it(from, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path f = it->path();
    const std::string name = f.filename().string();
    if (isKindFile(kind, name)) continue;
    std::error_code cec;
    if (it->is_regular_file(cec) && !it->is_symlink(cec)) {
      fs::create_hard_link(f, to / f.filename(), cec);
      if (!cec) {
        linked.push_back(name);
        continue;
      }
    }
    cec.clear();
    fs::copy(f, to / f.filename(), fs::copy_options::recursive | fs::copy_options::copy_symlinks, cec);
    if (cec) throw InputError(f.string(), "cannot carry it over into the new folder: " + cec.message());
  }
  if (ec) throw InputError(from.string(), "cannot list the existing folder: " + ec.message());
  return linked;
}

void syncPath(const fs::path& p, int flags) {
  int fd = ::open(p.c_str(), flags);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

// Makes everything under `dir` durable before the rename publishes it: after
// a power loss the target must be the old folder or the new one complete,
// never new names over empty files (ext4 allocates blocks late, and its
// rename heuristic covers files replaced by rename, not a folder). Two
// passes: first start the write-back of every file, then wait for each.
// One fsync per file as it was written cost one journal commit each, 20-100
// ms for a plan folder on these VMs; started together, the first wait
// commits them all (docs/performance.md, "Writes").
// `linked`: names in `dir` hard-linked from the previous folder (carryOver),
// whose data is not new.
void syncTree(const fs::path& dir, const std::vector<std::string>& linked) {
  std::vector<int> fds;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code tec;
    if (it.depth() == 0 && std::find(linked.begin(), linked.end(), it->path().filename().string()) != linked.end())
      continue;
    if (!it->is_regular_file(tec) && !it->is_directory(tec)) continue;
    const bool is_dir = it->is_directory(tec);
    const int fd = ::open(it->path().c_str(), O_RDONLY | O_CLOEXEC | (is_dir ? O_DIRECTORY : 0));
    if (fd < 0) continue;
    if (!is_dir) ::sync_file_range(fd, 0, 0, SYNC_FILE_RANGE_WRITE);
    fds.push_back(fd);
  }
  std::string failed;
  for (int fd : fds) {
    if (::fdatasync(fd) != 0 && errno != EINVAL && failed.empty()) failed = std::strerror(errno);
    ::close(fd);
  }
  syncPath(dir, O_RDONLY | O_DIRECTORY);
  if (!failed.empty()) throw InputError(dir.string(), "write failed: " + failed);
}
}  // namespace

namespace {
fs::path normalTarget(const fs::path& target) {
  fs::path t = target;
  if (t.filename().empty() || t.filename() == "." || t.filename() == "..") t = fs::absolute(t).lexically_normal();
  if (t.filename().empty()) t = t.parent_path();
  return t;
}

// The constructor's refusals that need no work done: a target that is a
// file, a parent that is a file or cannot be written (/proc, a read-only
// mount). Probed with a folder made and removed in the nearest existing
// ancestor, because permission bits do not tell (root, /proc, ro mounts).
// Without it `prepare -o /proc/x` refused only after its whole run.
void checkWritable(const fs::path& target) {
  std::error_code ec;
  if (fs::exists(target, ec) && !fs::is_directory(target, ec))
    throw InputError(target.string(), "exists and is not a folder");
  fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  while (!fs::exists(parent, ec) && parent.has_parent_path() && parent != parent.parent_path())
    parent = parent.parent_path();
  if (!fs::is_directory(parent, ec))
    throw InputError(target.string(), "cannot create the parent folder: " + parent.string() + " is not a folder");
  const fs::path probe = siblingTemp(parent / target.filename(), "probe");
  if (!fs::create_directory(probe, ec) || ec)
    throw InputError(target.string(), "cannot write in " + parent.string() + ": " +
                                          (ec ? ec.message() : std::string("folder exists")));
  fs::remove(probe, ec);
}

// Replace: refused when the target holds a name `kind` does not write.
void checkOnlyKindFiles(const fs::path& target, const FolderKind& kind) {
  std::error_code ec;
  if (!fs::is_directory(target, ec)) return;
  std::vector<std::string> foreign;
  for (fs::directory_iterator it(target, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    if (!isKindFile(kind, n)) foreign.push_back(n);
  }
  if (ec) throw InputError(target.string(), "cannot list the existing folder: " + ec.message());
  if (foreign.empty()) return;
  std::sort(foreign.begin(), foreign.end());
  const std::string more = foreign.size() > 1 ? " and " + std::to_string(foreign.size() - 1) + " more" : "";
  throw InputError(target.string(), "holds '" + foreign.front() + "'" + more + ", which is not part of " + kind.what +
                                        "; the output folder is replaced whole, so name a new or empty folder, or one "
                                        "climbcover wrote");
}
}  // namespace

void AtomicDir::checkReplaceable(const fs::path& target, const FolderKind& kind) {
  checkWritable(normalTarget(target));
  checkOnlyKindFiles(target, kind);
}

AtomicDir::AtomicDir(const fs::path& target, const FolderKind& kind, Existing existing)
    : target_(normalTarget(target)) {
  // No probe here: making the temporary folder below is the writability test.
  if (existing == Existing::replace) checkOnlyKindFiles(target_, kind);
  std::error_code ec;
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec) throw InputError(target_.string(), "cannot create the parent folder: " + ec.message());
  cleanStale(target_);
  if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
    throw InputError(target_.string(), "exists and is not a folder");
  tmp_ = siblingTemp(target_, "tmp");
  if (!fs::create_directory(tmp_, ec) || ec)
    throw InputError(target_.string(), "cannot write in " + parent.string() + ": " +
                                           (ec ? ec.message() : std::string("folder exists")));
  if (existing == Existing::update && fs::is_directory(target_, ec)) {
    try {
      linked_ = carryOver(target_, tmp_, kind);
    } catch (...) {
      fs::remove_all(tmp_, ec);  // no destructor runs for a throwing constructor
      throw;
    }
  }
}

AtomicDir::~AtomicDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

void AtomicDir::fill(const std::function<void(const fs::path&)>& write) {
  try {
    write(tmp_);
  } catch (const InputError& e) {
    std::string m = e.what();
    const std::string from = tmp_.string(), to = target_.string();
    for (std::size_t at = m.find(from); at != std::string::npos; at = m.find(from, at + to.size()))
      m.replace(at, from.size(), to);
    throw InputError(m);
  }
}

void AtomicDir::commit() {
  std::error_code ec;
  try {
    syncTree(tmp_, linked_);
  } catch (const InputError&) {
    throw InputError(target_.string(), "write failed: the disk did not accept the new files");
  }
  fs::path old;
  if (fs::exists(target_, ec)) {
    // One atomic exchange: at every instant the target is either the old
    // folder or the new one, even if the process is killed right here. The
    // temporary name then holds the old folder, removed below.
    if (::renameat2(AT_FDCWD, tmp_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
      committed_ = true;
      const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
      syncPath(parent, O_RDONLY | O_DIRECTORY);
      fs::remove_all(tmp_, ec);
      return;
    }
    // Filesystems without RENAME_EXCHANGE: move the old folder aside first
    // (a kill between the two renames is repaired by cleanStale).
    old = siblingTemp(target_, "old");
    fs::rename(target_, old, ec);
    if (ec) throw InputError(target_.string(), "cannot replace the existing folder: " + ec.message());
  }
  fs::rename(tmp_, target_, ec);
  if (ec) {
    std::error_code ec2;
    if (!old.empty()) fs::rename(old, target_, ec2);  // put the old one back
    throw InputError(target_.string(), "cannot move the new folder into place: " + ec.message());
  }
  committed_ = true;
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  syncPath(parent, O_RDONLY | O_DIRECTORY);
  if (!old.empty()) fs::remove_all(old, ec);
}

namespace {
void writeFileImpl(const fs::path& file, const std::string& data, bool sync) {
  // A name carried over by hard link (AtomicDir, Existing::update) shares its
  // bytes with the previous folder: truncating it would change that folder
  // before the commit. A new file in its place leaves the old one whole.
  struct stat st;
  if (::lstat(file.c_str(), &st) == 0 && S_ISREG(st.st_mode) && st.st_nlink > 1) ::unlink(file.c_str());
  int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(file.string(), std::string("cannot open for writing: ") + std::strerror(errno));
  const char* p = data.data();
  std::size_t left = data.size();
  while (left > 0) {
    ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      int e = errno;
      ::close(fd);
      throw InputError(file.string(), std::string("write failed: ") + std::strerror(e));
    }
    p += n;
    left -= std::size_t(n);
  }
  // Durable later, all files together: AtomicDir::commit (syncTree) or
  // writeFileAtomic waits for it; here the write-back only starts.
  if (sync) {
    if (::fdatasync(fd) != 0 && errno != EINVAL) {
      int e = errno;
      ::close(fd);
      throw InputError(file.string(), std::string("write failed: ") + std::strerror(e));
    }
  } else {
    ::sync_file_range(fd, 0, 0, SYNC_FILE_RANGE_WRITE);
  }
  if (::close(fd) != 0) throw InputError(file.string(), std::string("write failed: ") + std::strerror(errno));
}

}  // namespace

void writeFile(const fs::path& file, const std::string& data) { writeFileImpl(file, data, false); }

void writeFileAtomic(const fs::path& file, const std::string& data) {
  writeFileAtomicWith(file, [&](const fs::path& tmp) { writeFileImpl(tmp, data, false); });
}

void writeFileAtomicWith(const fs::path& file, const std::function<void(const fs::path&)>& write) {
  cleanStale(file);
  const fs::path tmp = siblingTemp(file, "tmp");
  try {
    write(tmp);
    // Durable before the rename, whoever wrote it.
    const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || (::fdatasync(fd) != 0 && errno != EINVAL)) {
      const int e = errno;
      if (fd >= 0) ::close(fd);
      throw InputError(file.string(), std::string("write failed: ") + std::strerror(e));
    }
    ::close(fd);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(file.string(), "cannot move into place: " + ec.message());
  }
}

std::string readFile(const fs::path& file) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw InputError(file.string(), "is a folder, not a file");
  // One buffer of the file's size, filled by read(2): a stringstream grew
  // by doubling and copied the whole file once more, and its fresh pages
  // were a sixth of `plan`'s page faults (a fault costs the VM ~20 us).
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(file.string(), "cannot be opened (missing or unreadable)");
  struct stat st {};
  std::string data;
  if (::fstat(fd, &st) == 0 && st.st_size > 0) data.resize(std::size_t(st.st_size));
  std::size_t used = 0;
  for (;;) {
    if (used == data.size()) data.resize(std::max<std::size_t>(4096, 2 * data.size()));  // grew, or no size (a pipe)
    const ssize_t n = ::read(fd, &data[used], data.size() - used);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ::close(fd);
      throw InputError(file.string(), "read failed");
    }
    if (n == 0) break;
    used += std::size_t(n);
  }
  ::close(fd);
  data.resize(used);
  return data;
}

}  // namespace climbcover::io
