// assimp in a child process. assimp's readers have a long record of crashes
// and endless loops on malformed files (the fuzzer keeps finding new ones:
// docs/reliability.md), and a crash inside a library cannot be caught in the
// process that suffers it. So the child reads the file and streams what it
// read back through a pipe; the parent turns a child that dies, reports a
// sanitizer error or runs past its deadline into an InputError naming the
// file. Rules and repair, our own code, stay in the parent.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "assimp_read.hpp"
#include "climbcover/core/error.hpp"

namespace climbcover::detail {
namespace {

// What the child sends first: the outcome.
enum Outcome : char { kScene = 'S', kInputError = 'E', kFailure = 'F' };

class Writer {
 public:
  explicit Writer(int fd) : fd_(fd) {}
  void bytes(const void* p, std::size_t n) {
    const char* c = static_cast<const char*>(p);
    while (n > 0) {
      const ssize_t w = ::write(fd_, c, n);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) ::_exit(3);  // the parent is gone or gave up
      c += w;
      n -= std::size_t(w);
    }
  }
  void u64(std::uint64_t v) { bytes(&v, sizeof v); }
  void f64(double v) { bytes(&v, sizeof v); }
  void str(const std::string& s) {
    u64(s.size());
    bytes(s.data(), s.size());
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    u64(v.size());
    bytes(v.data(), v.size() * sizeof(T));
  }

 private:
  int fd_;
};

struct ChildDied {};     // end of stream before the message was complete
struct ChildTooSlow {};  // the deadline passed

class Reader {
 public:
  Reader(int fd, std::chrono::steady_clock::time_point deadline) : fd_(fd), deadline_(deadline) {}
  void bytes(void* p, std::size_t n) {
    char* c = static_cast<char*>(p);
    while (n > 0) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - std::chrono::steady_clock::now());
      if (left.count() <= 0) throw ChildTooSlow{};
      pollfd pfd{fd_, POLLIN, 0};
      const int ready = ::poll(&pfd, 1, int(std::min<long long>(left.count(), 1000)));
      if (ready < 0 && errno == EINTR) continue;
      if (ready <= 0) continue;  // re-check the deadline
      const ssize_t r = ::read(fd_, c, n);
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) throw ChildDied{};
      c += r;
      n -= std::size_t(r);
    }
  }
  std::uint64_t u64() {
    std::uint64_t v;
    bytes(&v, sizeof v);
    return v;
  }
  double f64() {
    double v;
    bytes(&v, sizeof v);
    return v;
  }
  std::string str() {
    std::string s(count(1), '\0');
    bytes(s.data(), s.size());
    return s;
  }
  template <class T>
  void vec(std::vector<T>& v) {
    v.resize(count(sizeof(T)));
    bytes(v.data(), v.size() * sizeof(T));
  }

 private:
  // A length the child sent. It is our own code, but a stream cut short by a
  // crash must not turn into a giant allocation.
  std::size_t count(std::size_t item) {
    const std::uint64_t n = u64();
    if (n > (std::uint64_t(1) << 40) / item) throw ChildDied{};
    return std::size_t(n);
  }
  int fd_;
  std::chrono::steady_clock::time_point deadline_;
};

[[noreturn]] void child(int fd, const std::string& file, std::size_t max_triangles) {
  // Die with the parent (a killed `prepare` must not leave assimp running),
  // and keep assimp's and a sanitizer's messages off the user's terminal:
  // the parent says in one line what happened.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  const int null = ::open("/dev/null", O_WRONLY);
  if (null >= 0) ::dup2(null, STDERR_FILENO);
  Writer w(fd);
  try {
    const RawScene s = readWithAssimp(file, max_triangles);
    w.bytes("S", 1);
    w.u64(s.parts.size());
    for (std::size_t k = 0; k < s.parts.size(); ++k) {
      w.str(s.parts[k].name);
      w.str(s.parts[k].material);
      w.vec(s.soups[k].points);
      w.vec(s.soups[k].triangles);
    }
    w.u64(s.triangles);
    w.f64(s.max_abs);
  } catch (const InputError& e) {
    w.bytes("E", 1);
    w.str(e.what());
  } catch (const std::exception& e) {
    w.bytes("F", 1);
    w.str(e.what());
  } catch (...) {
    w.bytes("F", 1);
    w.str("unknown exception");
  }
  // No exit handlers: they belong to the parent (and a leak check of
  // assimp's allocations would only repeat what the suppressions say).
  ::_exit(0);
}

RawScene receive(Reader& r, const std::string& file) {
  char outcome = 0;
  r.bytes(&outcome, 1);
  if (outcome == kInputError) throw InputError(r.str());
  if (outcome == kFailure) throw std::runtime_error(file + ": reading the mesh failed: " + r.str());
  if (outcome != kScene) throw ChildDied{};
  RawScene s;
  s.parts.resize(r.u64());
  s.soups.resize(s.parts.size());
  for (std::size_t k = 0; k < s.parts.size(); ++k) {
    s.parts[k].name = r.str();
    s.parts[k].material = r.str();
    r.vec(s.soups[k].points);
    r.vec(s.soups[k].triangles);
  }
  s.triangles = r.u64();
  s.max_abs = r.f64();
  return s;
}


std::string signalName(int sig) {
  const char* abbrev = ::sigabbrev_np(sig);  // "SEGV"
  return "signal " + std::to_string(sig) + (abbrev ? std::string(", SIG") + abbrev : std::string());
}

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", s);
  return text;
}

// A sanitizer build reports a fault and exits with status 1 instead of
// dying of the signal.
std::string howItEnded(int status) {
  if (WIFSIGNALED(status)) return signalName(WTERMSIG(status));
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  return "status " + std::to_string(status);
}

}  // namespace

RawScene readWithAssimpIsolated(const std::string& file, std::size_t max_triangles, double timeout_s) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(file + ": cannot create a pipe: " + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int e = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(file + ": cannot start the reader process: " + std::strerror(e));
  }
  if (pid == 0) {
    ::close(fds[0]);
    child(fds[1], file, max_triangles);
  }
  ::close(fds[1]);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<long long>(std::ceil(timeout_s * 1000)));
  Reader reader(fds[0], deadline);
  const auto reap = [&](bool kill) {
    ::close(fds[0]);
    if (kill) ::kill(pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return status;
  };
  const std::string advice = ": the file is damaged, or uses something its reader cannot handle; "
                             "export it again (binary PLY, glTF or OBJ read best)";
  RawScene s;
  try {
    s = receive(reader, file);
  } catch (const ChildTooSlow&) {
    reap(true);
    throw InputError(file, "assimp did not finish reading it in " + seconds(timeout_s) + " s" + advice);
  } catch (const ChildDied&) {
    const int status = reap(true);
    throw InputError(file, "assimp crashed reading it (" + howItEnded(status) + ")" + advice);
  } catch (...) {
    reap(false);
    throw;
  }
  reap(false);
  return s;
}

}  // namespace climbcover::detail
