#include "common/cli/interrupt_cleanup.h"

#include <signal.h>
#include <unistd.h>

#include <cstring>

#include "common/core/atomic_file.h"

namespace wtex::cli {

namespace {

const char* g_tool = "wtex";

// Only async-signal-safe calls here: unlink (inside the registry walk),
// write and _exit. No destructor runs, so the registry is what finds the
// temporary files.
void on_signal(int sig) {
  remove_pending_temp_files();
  const char* what = sig == SIGINT ? ": interrupted (SIGINT); no output written (temporary files removed)\n"
                                   : ": terminated (SIGTERM); no output written (temporary files removed)\n";
  ssize_t ignored = ::write(2, g_tool, std::strlen(g_tool));
  ignored = ::write(2, what, std::strlen(what));
  (void)ignored;
  ::_exit(128 + sig);
}

}  // namespace

void install_interrupt_cleanup(const char* tool) {
  g_tool = tool;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  // A second signal while the first is handled waits: one exit.
  sigaddset(&sa.sa_mask, SIGINT);
  sigaddset(&sa.sa_mask, SIGTERM);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace wtex::cli
