// Runs the climbcover binary as a user would, for the bad-input and fault
// tests: fork + exec with stdout and stderr captured, stdin closed, and a
// deadline, so that a hang is reported as a failure instead of stalling
// the suite. `start` returns the child's pid for the SIGKILL tests.
#pragma once
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

namespace climbcover::clitest {

struct CliResult {
  int status = -1;   // exit status, or -1 when killed by a signal
  int signal = 0;    // the signal that ended it, 0 when it exited
  bool hung = false; // the deadline passed and the test killed it
  std::string out, err;
};

inline std::size_t lineCount(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Starts CLIMBCOVER_EXE with `args`; its streams go to `capture`.out/.err.
// `max_file_bytes` >= 0 limits the size of any file it writes (RLIMIT_FSIZE,
// SIGXFSZ ignored): writes beyond fail with EFBIG, like a disk that fills up.
inline pid_t startCli(const std::vector<std::string>& args, const std::filesystem::path& capture,
                      long max_file_bytes = -1) {
  const std::string out = capture.string() + ".out", err = capture.string() + ".err";
  // argv is built before fork: the child only calls async-signal-safe functions.
  std::string exe = CLIMBCOVER_EXE;
  std::vector<std::string> copy = args;
  std::vector<char*> argv{exe.data()};
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int in = ::open("/dev/null", O_RDONLY);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || o < 0 || e < 0) ::_exit(125);
    if (max_file_bytes >= 0) {
      ::signal(SIGXFSZ, SIG_IGN);
      const rlimit lim{rlim_t(max_file_bytes), rlim_t(max_file_bytes)};
      if (::setrlimit(RLIMIT_FSIZE, &lim) != 0) ::_exit(125);
    }
    ::dup2(in, 0);
    ::dup2(o, 1);
    ::dup2(e, 2);
    ::execv(exe.c_str(), argv.data());
    ::_exit(126);
  }
  return pid;
}

// Waits for `pid` (killing it after `timeout`) and collects its output.
inline CliResult waitCli(pid_t pid, const std::filesystem::path& capture,
                         std::chrono::seconds timeout = std::chrono::seconds(120)) {
  CliResult r;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int ws = 0;
  while (::waitpid(pid, &ws, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      r.hung = true;
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &ws, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFEXITED(ws)) r.status = WEXITSTATUS(ws);
  if (WIFSIGNALED(ws)) r.signal = WTERMSIG(ws);
  r.out = slurp(capture.string() + ".out");
  r.err = slurp(capture.string() + ".err");
  return r;
}

// In the sanitizer build, LeakSanitizer's tracer sometimes crashes at a
// command's exit, after the command's work is done: it reads a bogus
// dynamic-TLS record (module 9, "DTLS 9 at 0x11b0") of the libraries the
// plugins dlopen, prints "Tracer caught signal 11" and "LeakSanitizer has
// encountered a fatal error", and the exit status becomes 1. That is a fault
// of GCC 12's LSan, not of the command (docs/reliability.md, "LSan's tracer
// crash"), so such a run is run again, up to twice; any other result,
// leaks reported included, is returned as it is.
inline CliResult runCli(const std::vector<std::string>& args, const std::filesystem::path& capture,
                        std::chrono::seconds timeout = std::chrono::seconds(120)) {
  CliResult r = waitCli(startCli(args, capture), capture, timeout);
  for (int retry = 0; retry < 2; ++retry) {
    const bool tracer_crash = r.err.find("Tracer caught signal") != std::string::npos &&
                              r.err.find("LeakSanitizer has encountered a fatal error") != std::string::npos;
    if (!tracer_crash) break;
    r = waitCli(startCli(args, capture), capture, timeout);
  }
  return r;
}

// Every file below `dir` (relative path -> bytes), to compare folders byte
// for byte before and after a failed or killed command.
inline std::vector<std::pair<std::string, std::string>> snapshot(const std::filesystem::path& dir) {
  std::vector<std::pair<std::string, std::string>> out;
  if (!std::filesystem::exists(dir)) return out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.emplace_back(std::filesystem::relative(e.path(), dir).string(), slurp(e.path()));
  std::sort(out.begin(), out.end());
  return out;
}

using Snapshot = std::vector<std::pair<std::string, std::string>>;

// Entries of `dir` that belong to writes of `name`: `.<name>.*`, the
// temporary and set-aside folders a finished command must not leave.
inline std::vector<std::string> siblingsOf(const std::filesystem::path& dir, const std::string& name) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("." + name + ".", 0) == 0) out.push_back(n);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace climbcover::clitest
