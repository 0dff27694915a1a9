// Running a project program as a child process for the robustness tests:
// with extra environment variables, a wall-clock limit (a hang is killed and
// reported, not waited for), its peak memory (wait4's ru_maxrss) and, for
// the interruption tests, a way to catch it stopped at a chosen point
// (tests/robustness/interrupt/stop_shim.c) and kill it there.
#pragma once

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace wtex_robust {

namespace fs = std::filesystem;

struct ChildResult {
  bool exited = false;      // exited normally (exit_code is valid)
  int exit_code = -1;
  int signal = 0;           // the signal that ended it, when !exited
  bool timed_out = false;   // killed by us at the wall-clock limit
  bool stopped = false;     // caught stopped (only with Options::expect_stop)
  pid_t pid = -1;
  long max_rss_kb = 0;
  std::string output;       // stdout + stderr
};

struct ChildOptions {
  std::vector<std::string> env;  // "NAME=value" added to the environment
  double timeout_s = 300;
  // Return as soon as the child stops itself (SIGSTOP), leaving it stopped;
  // the caller inspects the files and calls kill_stopped().
  bool expect_stop = false;
  // Shell prefix run before exec (e.g. "ulimit -f 64"): the command then
  // runs through /bin/sh -c.
  std::string shell_prefix;
};

inline ChildResult run_child(const std::vector<std::string>& argv, const fs::path& log, const ChildOptions& opt = {}) {
  ChildResult r;
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    for (const std::string& e : opt.env) ::putenv(const_cast<char*>(e.c_str()));
    std::vector<std::string> args = argv;
    if (!opt.shell_prefix.empty()) {
      std::string cmd = opt.shell_prefix + "; exec";
      for (const std::string& a : argv) cmd += " '" + a + "'";
      args = {"/bin/sh", "-c", cmd};
    }
    std::vector<char*> cargs;
    for (std::string& a : args) cargs.push_back(a.data());
    cargs.push_back(nullptr);
    ::execv(cargs[0], cargs.data());
    ::_exit(127);
  }
  r.pid = pid;
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  struct rusage usage {};
  while (true) {
    const pid_t w = ::wait4(pid, &status, WNOHANG | (opt.expect_stop ? WUNTRACED : 0), &usage);
    if (w == pid) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > opt.timeout_s) {
      ::kill(pid, SIGKILL);
      ::wait4(pid, &status, 0, &usage);
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  r.max_rss_kb = usage.ru_maxrss;
  if (WIFSTOPPED(status)) r.stopped = true;
  else if (WIFEXITED(status)) {
    r.exited = true;
    r.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.signal = WTERMSIG(status);
  }
  if (!r.stopped) {
    std::ifstream in(log);
    r.output.assign(std::istreambuf_iterator<char>(in), {});
  }
  return r;
}

// SIGKILL a child caught stopped and reap it.
inline void kill_stopped(ChildResult& r) {
  ::kill(r.pid, SIGKILL);
  int status = 0;
  ::waitpid(r.pid, &status, 0);
  r.stopped = false;
  r.signal = SIGKILL;
}

inline std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Every regular file under `dir` (relative path -> contents): a snapshot to
// compare a folder before and after an interrupted rewrite.
inline std::vector<std::pair<std::string, std::string>> snapshot(const fs::path& dir) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.emplace_back(fs::relative(e.path(), dir).string(), read_all(e.path()));
  std::sort(out.begin(), out.end());
  return out;
}

// Names in `dir` that contain `part`.
inline std::vector<std::string> entries_containing(const fs::path& dir, const std::string& part) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(part) != std::string::npos) out.push_back(e.path().filename().string());
  return out;
}

}  // namespace wtex_robust
