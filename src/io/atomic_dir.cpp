#include "climbcover/io/atomic_dir.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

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

void syncPath(const fs::path& p, int flags) {
  int fd = ::open(p.c_str(), flags);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}
}  // namespace

AtomicDir::AtomicDir(const fs::path& target) : target_(target) {
  if (target_.filename().empty() || target_.filename() == "." || target_.filename() == "..")
    target_ = fs::absolute(target_).lexically_normal();
  if (target_.filename().empty()) target_ = target_.parent_path();
  std::error_code ec;
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec) throw InputError(target_.string(), "cannot create the parent folder: " + ec.message());
  if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
    throw InputError(target_.string(), "exists and is not a folder");
  tmp_ = siblingTemp(target_, "tmp");
  if (!fs::create_directory(tmp_, ec) || ec)
    throw InputError(target_.string(), "cannot write in " + parent.string() + ": " +
                                           (ec ? ec.message() : std::string("folder exists")));
}

AtomicDir::~AtomicDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

void AtomicDir::commit() {
  std::error_code ec;
  syncPath(tmp_, O_RDONLY | O_DIRECTORY);
  fs::path old;
  if (fs::exists(target_, ec)) {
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

void writeFile(const fs::path& file, const std::string& data) {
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
  if (::fsync(fd) != 0 && errno != EINVAL) {
    int e = errno;
    ::close(fd);
    throw InputError(file.string(), std::string("write failed: ") + std::strerror(e));
  }
  if (::close(fd) != 0) throw InputError(file.string(), std::string("write failed: ") + std::strerror(errno));
}

void writeFileAtomic(const fs::path& file, const std::string& data) {
  const fs::path tmp = siblingTemp(file, "tmp");
  try {
    writeFile(tmp, data);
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
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot be opened (missing or unreadable)");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(file.string(), "read failed");
  return ss.str();
}

}  // namespace climbcover::io
