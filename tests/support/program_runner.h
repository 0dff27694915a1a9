// Helpers for tests that run the project's programs: where they are, running
// one with its output captured, and a per-process scratch folder that is
// removed when the test process exits (ctest runs each test in its own
// process, so nothing stale is reused between tests).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace wtex_test {

namespace fs = std::filesystem;

// A program built by this build (WTEX_BINARY_DIR comes from wtex_add_test).
inline fs::path program(const std::string& name) { return fs::path(WTEX_BINARY_DIR) / "bin" / name; }

// <tmp>/<prefix>_<pid>, created on first use and removed at exit.
inline fs::path process_scratch(const std::string& prefix) {
  struct Root {
    fs::path path;
    explicit Root(const std::string& p) : path(fs::temp_directory_path() / (p + "_" + std::to_string(::getpid()))) {
      fs::create_directories(path);
    }
    ~Root() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static Root root(prefix);
  return root.path;
}

// Runs a shell command with stdout and stderr captured into *output (when
// given) through a file in `scratch`; returns the exit status (128 when the
// process did not exit normally).
inline int run_program(const std::string& cmd, const fs::path& scratch, std::string* output = nullptr) {
  const fs::path log = scratch / ("cmd_" + std::to_string(::getpid()) + ".log");
  const int rc = std::system((cmd + " > " + log.string() + " 2>&1").c_str());
  if (output) {
    std::ifstream in(log);
    *output = std::string(std::istreambuf_iterator<char>(in), {});
  }
  std::error_code ec;
  fs::remove(log, ec);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

}  // namespace wtex_test
