// No lost data: wtex-encode and wtex-simulate are stopped at chosen points
// of their crash-safe writes (stop_shim.c) and SIGKILLed there; the previous
// output must be intact and no partial output visible. A kill can leave a
// temporary ("<out>.tmp.<pid>" or a hidden ".<name>.partial-<pid>-<n>"
// folder): it is never at the output path and the next run for the same
// output removes it (docs/security.md, "Interrupted writes"). A full disk
// (ulimit -f) gives a clear error and nothing partial.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "common/container/container_reader.h"
#include "common/session/session_io.h"
#include "tests/robustness/support/child_process.h"
#include "tests/robustness/support/small_session.h"

using namespace wtex_robust;

namespace {

const std::string kShim = std::string("LD_PRELOAD=") + WTEX_STOP_SHIM;
// The shim is preloaded ahead of the sanitizer runtime under the asan preset.
std::string asan_options() {
  const char* base = std::getenv("ASAN_OPTIONS");
  return std::string("ASAN_OPTIONS=") + (base ? std::string(base) + ":" : "") + "verify_asan_link_order=0";
}

// --force: the runs after encode_previous replace its output.
std::vector<std::string> encode_args(const fs::path& session, const fs::path& out) {
  return {tool("wtex-encode"), session.string(), "-o", out.string(), "--ratio", "10", "-q", "--force"};
}

void expect_valid_container(const fs::path& path) {
  auto c = wtex::container::read_container(path);
  EXPECT_TRUE(c.ok()) << (c.ok() ? "" : c.error().message());
}

// Encodes once without interruption: the "previous output".
std::string encode_previous(const fs::path& out) {
  const auto r = run_child(encode_args(small_session(), out), scratch() / "prev.log");
  EXPECT_TRUE(r.exited && r.exit_code == 0) << r.output;
  return read_all(out);
}

// Runs wtex-encode until the shim stops it at `stop_env`, checks the files
// while it is stopped, kills it, and checks again.
void kill_encode_at(const std::vector<std::string>& stop_env, const std::string& name, bool with_previous) {
  const bool partial = std::find(stop_env.begin(), stop_env.end(), "WTEX_STOP_PARTIAL=1") != stop_env.end();
  const fs::path dir = scratch() / name;
  fs::create_directories(dir);
  const fs::path out = dir / "object.wtex";
  const std::string previous = with_previous ? encode_previous(out) : std::string();
  if (with_previous) {
    ASSERT_FALSE(previous.empty());
  }

  ChildOptions opt;
  opt.env = {kShim, asan_options()};
  opt.env.insert(opt.env.end(), stop_env.begin(), stop_env.end());
  opt.expect_stop = true;
  auto r = run_child(encode_args(small_session(), out), dir / "killed.log", opt);
  ASSERT_TRUE(r.stopped) << "wtex-encode never reached the stop point (" << stop_env.back() << "): " << r.output;
  const fs::path temp = dir / ("object.wtex.tmp." + std::to_string(r.pid));
  EXPECT_TRUE(fs::exists(temp)) << "the write in progress should be in " << temp;
  const uint64_t temp_size = fs::exists(temp) ? fs::file_size(temp) : 0;
  if (partial) {
    EXPECT_GT(temp_size, 0u) << "the temporary should be half written";
  }
  kill_stopped(r);

  // The previous output is untouched; without one there is no output at all.
  if (with_previous) {
    EXPECT_EQ(read_all(out), previous);
    expect_valid_container(out);
  } else {
    EXPECT_FALSE(fs::exists(out));
  }
  // What the kill left is only the temporary, never at the output path.
  for (const std::string& e : entries_containing(dir, "object.wtex"))
    EXPECT_TRUE(e == "object.wtex" || e == temp.filename().string()) << e;

  // The next run replaces the output and removes the dead writer's temporary.
  const auto again = run_child(encode_args(small_session(), out), dir / "again.log");
  ASSERT_TRUE(again.exited && again.exit_code == 0) << again.output;
  expect_valid_container(out);
  EXPECT_FALSE(fs::exists(temp)) << "the stale temporary of the killed run was not cleaned";
  EXPECT_TRUE(entries_containing(dir, ".tmp.").empty());
}

}  // namespace

// The container is written with one write(); the shim lets half of it
// through, then the process is killed.
TEST(KillEncode, MidWriteKeepsThePreviousOutput) {
  kill_encode_at({"WTEX_STOP_PARTIAL=1", "WTEX_STOP_AT_TEMP_WRITE=1"}, "encode_mid_write", true);
}

TEST(KillEncode, JustBeforeTheRenameKeepsThePreviousOutput) {
  // Written and flushed, not yet renamed: the complete temporary is unused.
  kill_encode_at({"WTEX_STOP_BEFORE_FILE_RENAME=object.wtex.tmp."}, "encode_before_rename", true);
}

TEST(KillEncode, FirstOutputLeavesNothingAtTheOutputPath) {
  kill_encode_at({"WTEX_STOP_PARTIAL=1", "WTEX_STOP_AT_TEMP_WRITE=1"}, "encode_first", false);
}

namespace {

std::vector<std::string> simulate_args(const fs::path& out) {
  return {tool("wtex-simulate"), scene_file().string(), "-o", out.string(), "--quiet", "--force"};
}

void kill_simulate_at(const std::string& stop_env, const std::string& name) {
  const fs::path dir = scratch() / name;
  fs::create_directories(dir);
  const fs::path out = dir / "session";
  {
    const auto r = run_child(simulate_args(out), dir / "prev.log");
    ASSERT_TRUE(r.exited && r.exit_code == 0) << r.output;
  }
  // A marker only the previous session has, to tell it from a new one.
  std::ofstream(out / "previous.txt") << "previous";
  const auto before = snapshot(out);

  ChildOptions opt;
  opt.env = {kShim, asan_options(), stop_env};
  opt.expect_stop = true;
  auto r = run_child(simulate_args(out), dir / "killed.log", opt);
  ASSERT_TRUE(r.stopped) << "wtex-simulate never reached the stop point (" << stop_env << "): " << r.output;
  kill_stopped(r);

  EXPECT_EQ(snapshot(out), before) << "the previous session changed";
  EXPECT_TRUE(wtex::load_session(out).ok());
  const auto partial = entries_containing(dir, ".session.partial-" + std::to_string(r.pid));
  EXPECT_EQ(partial.size(), 1u) << "the killed writer's hidden folder is where the rule says";

  const auto again = run_child(simulate_args(out), dir / "again.log");
  ASSERT_TRUE(again.exited && again.exit_code == 0) << again.output;
  EXPECT_TRUE(wtex::load_session(out).ok());
  EXPECT_FALSE(fs::exists(out / "previous.txt")) << "the session was not replaced";
  EXPECT_TRUE(entries_containing(dir, ".partial-").empty()) << "stale partial session folders remain";
}

}  // namespace

TEST(KillSimulate, MidSessionKeepsThePreviousSession) {
  kill_simulate_at("WTEX_STOP_AT_TEMP_WRITE=5", "simulate_mid");
}

TEST(KillSimulate, BeforeTheFinalSwapKeepsThePreviousSession) {
  kill_simulate_at("WTEX_STOP_BEFORE_DIR_RENAME=.session.partial-", "simulate_swap");
}

// A full disk (here a file size limit; SIGXFSZ ignored, so write() fails
// with EFBIG as it would with ENOSPC) is a named error with no output.
TEST(DiskFull, EncodeFailsCleanly) {
  const fs::path dir = scratch() / "full_encode";
  fs::create_directories(dir);
  const fs::path out = dir / "object.wtex";
  ChildOptions opt;
  opt.shell_prefix = "trap '' XFSZ; ulimit -f 1";
  const auto r = run_child(encode_args(small_session(), out), dir / "full.log", opt);
  ASSERT_TRUE(r.exited) << "killed by signal " << r.signal << ": " << r.output;
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("object.wtex"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(entries_containing(dir, ".tmp.").empty());
}

TEST(DiskFull, SimulateFailsCleanly) {
  const fs::path dir = scratch() / "full_simulate";
  fs::create_directories(dir);
  const fs::path out = dir / "session";
  ChildOptions opt;
  opt.shell_prefix = "trap '' XFSZ; ulimit -f 1";
  const auto r = run_child({tool("wtex-simulate"), scene_file().string(), "-o", out.string(), "--quiet"},
                           dir / "full.log", opt);
  ASSERT_TRUE(r.exited) << "killed by signal " << r.signal << ": " << r.output;
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(entries_containing(dir, ".partial-").empty());
}
