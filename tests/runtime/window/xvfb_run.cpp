#include "xvfb_run.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

#include "../headless/runtime_test_util.h"

namespace window_test {

namespace {
namespace fs = std::filesystem;
using runtime_test::run;
using runtime_test::scratch;

// Under the asan preset (LSAN_OPTIONS names a suppressions file) the
// viewer also gets the X11/GLFW suppressions of lsan_window.supp, merged
// into one file because LSAN_OPTIONS takes a single one.
std::string lsan_env() {
  const char* opts = std::getenv("LSAN_OPTIONS");
  if (!opts) return "";
  const std::string o = opts;
  const size_t at = o.find("suppressions=");
  std::string merged_text;
  if (at != std::string::npos) {
    const size_t end = o.find(':', at);
    const std::string file = o.substr(at + 13, end == std::string::npos ? std::string::npos : end - at - 13);
    std::ifstream in(file);
    merged_text.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ifstream mine(fs::path(WTEX_SOURCE_DIR) / "tests/runtime/window/lsan_window.supp");
  merged_text += '\n';
  merged_text.append(std::istreambuf_iterator<char>(mine), std::istreambuf_iterator<char>());
  const fs::path merged = scratch() / "lsan_merged.supp";
  std::ofstream(merged) << merged_text;
  return "LSAN_OPTIONS=suppressions=" + merged.string() + ":print_suppressions=0 ";
}

std::string xvfb() { return lsan_env() + "xvfb-run -a -s '-screen 0 1024x768x24' "; }

}  // namespace

// xvfb-run -a picks a free display number, racing with other X servers that
// start at the same moment (ctest -j): a server that failed to start is
// retried. xvfb-run exits 5 of its own when it fails to remove its
// temporary directory, after the command has run (seen under the asan
// preset), so the command writes its exit status to a file, and that is
// what is returned; xvfb-run's status only when the command never ran.
int run_xvfb(const std::string& args, std::string* log) {
  static int calls = 0;
  const fs::path status_file =
      scratch() / ("xvfb_status_" + std::to_string(getpid()) + "_" + std::to_string(calls++) + ".txt");
  std::string quoted;  // args inside single quotes for sh -c
  for (char c : args) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  const std::string command = "sh -c '" + quoted + "; echo $? > " + status_file.string() + "'";
  int rc = 0;
  for (int attempt = 0; attempt < 3; ++attempt) {
    fs::remove(status_file);
    rc = run(xvfb() + command, log);
    if (log->find("Xvfb failed to start") == std::string::npos) break;
  }
  std::ifstream in(status_file);
  int status = 0;
  if (in >> status) rc = status;
  fs::remove(status_file);
  return rc;
}

}  // namespace window_test
