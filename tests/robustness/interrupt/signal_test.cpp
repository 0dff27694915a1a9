// Ctrl-C (SIGINT) or a kill (SIGTERM) during an encode: wtex-encode removes
// its temporary container and exits 130 / 143 (128 + the signal), leaving
// neither an output nor a "<out>.tmp.<pid>". The stop shim holds the encode
// in the middle of writing its temporary file (the worst moment: the file
// exists and is half written); the signal is then sent and the process
// continued, so the handler runs exactly there.
#include <gtest/gtest.h>

#include <cstdlib>

#include "tests/robustness/support/child_process.h"
#include "tests/robustness/support/small_session.h"

using namespace wtex_robust;

namespace {

// Sends `sig` to the stopped child, lets it continue and reaps it.
ChildResult signal_stopped(ChildResult r, int sig) {
  ::kill(r.pid, sig);
  ::kill(r.pid, SIGCONT);
  int status = 0;
  ::waitpid(r.pid, &status, 0);
  r.stopped = false;
  r.exited = WIFEXITED(status);
  r.exit_code = r.exited ? WEXITSTATUS(status) : -1;
  r.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return r;
}

void interrupt_encode(int sig, int expected_status) {
  const fs::path dir = scratch() / ("signal_" + std::to_string(sig));
  fs::create_directories(dir);
  const fs::path out = dir / "object.wtex";
  ChildOptions opt;
  const char* asan = std::getenv("ASAN_OPTIONS");
  opt.env = {std::string("LD_PRELOAD=") + WTEX_STOP_SHIM, "WTEX_STOP_PARTIAL=1", "WTEX_STOP_AT_TEMP_WRITE=1",
             std::string("ASAN_OPTIONS=") + (asan ? std::string(asan) + ":" : "") + "verify_asan_link_order=0"};
  opt.expect_stop = true;
  const ChildResult stopped = run_child({tool("wtex-encode"), small_session().string(), "-o", out.string(), "--ratio",
                                         "10", "-q"},
                                        dir / "encode.log", opt);
  ASSERT_TRUE(stopped.stopped) << stopped.output;
  const fs::path temp = dir / ("object.wtex.tmp." + std::to_string(stopped.pid));
  ASSERT_TRUE(fs::exists(temp)) << "the write in progress should be in " << temp;

  const ChildResult r = signal_stopped(stopped, sig);
  EXPECT_TRUE(r.exited) << "ended by signal " << r.signal << " instead of exiting";
  EXPECT_EQ(r.exit_code, expected_status);
  EXPECT_FALSE(fs::exists(temp)) << "the temporary container was left behind";
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(entries_containing(dir, "object.wtex").empty());
  EXPECT_NE(read_all(dir / "encode.log").find("wtex-encode: "), std::string::npos);
}

}  // namespace

TEST(SignalEncode, SigintAndSigtermRemoveTheTemporaryAndExit128PlusTheSignal) {
  interrupt_encode(SIGINT, 130);
  interrupt_encode(SIGTERM, 143);
}
