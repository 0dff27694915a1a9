// Ctrl-C (SIGINT) and SIGKILL of the real program in the middle of a
// capture: no session appears, the finished shots stay, and --resume
// completes a session equal to an uninterrupted one.
#include <gtest/gtest.h>

#include "capture_tool_util.h"
#include "common/session/session_io.h"

using namespace capture_tool;

namespace {

fs::path work_folder(const fs::path& out) { return out.parent_path() / ("." + out.filename().string() + ".capture"); }

// An uninterrupted capture to compare with.
fs::path reference() {
  const fs::path out = scratch() / "reference";
  if (!fs::exists(out / "session.json")) {
    std::string log;
    if (run(capture_args("yuyv", out, "yuyv", 0), &log) != 0) throw std::runtime_error(log);
  }
  return out;
}

void expect_same_images(const fs::path& a_dir, const fs::path& b_dir) {
  auto a = wtex::load_session(a_dir), b = wtex::load_session(b_dir);
  ASSERT_TRUE(a.ok()) << a.error().message();
  ASSERT_TRUE(b.ok()) << b.error().message();
  ASSERT_EQ(a->images.size(), b->images.size());
  for (size_t i = 0; i < a->images.size(); ++i) {
    EXPECT_EQ(a->images[i].file, b->images[i].file);
    auto ia = wtex::load_session_image(*a, i), ib = wtex::load_session_image(*b, i);
    ASSERT_TRUE(ia.ok() && ib.ok());
    EXPECT_EQ(ia->data, ib->data) << a->images[i].file;
  }
}

// Starts a slow capture (0.4 s per step), waits for two finished shots,
// sends `sig`, and returns the wait status.
int interrupt_capture(const fs::path& out, int sig, std::string* log) {
  const fs::path log_file = scratch() / (out.filename().string() + ".log");
  const pid_t pid = spawn(capture_args("yuyv", out, "yuyv", 0.4), log_file);
  EXPECT_GT(pid, 0);
  const bool reached = wait_for_shots(out, 2);
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  *log = read_text(log_file);
  EXPECT_TRUE(reached) << *log;
  return status;
}

}  // namespace

TEST(CaptureInterruption, SigintLeavesAResumableCapture) {
  const fs::path ref = reference();
  const fs::path out = scratch() / "sigint";
  std::string log;
  const int status = interrupt_capture(out, SIGINT, &log);
  ASSERT_TRUE(WIFEXITED(status)) << log;
  EXPECT_EQ(WEXITSTATUS(status), 130) << log;
  EXPECT_NE(log.find("--resume"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out)) << "no session before the last shot";
  ASSERT_TRUE(fs::exists(work_folder(out) / "progress.json"));
  EXPECT_TRUE(fs::exists(work_folder(out) / "dark.exr"));

  // Without --resume the tool refuses to start over silently.
  EXPECT_NE(run(capture_args("yuyv", out, "yuyv", 0), &log), 0);
  EXPECT_NE(log.find("pass --resume"), std::string::npos) << log;
  // With other settings it refuses to resume, naming the setting.
  std::vector<std::string> other = capture_args("yuyv", out, "yuyv", 0);
  for (size_t i = 0; i + 1 < other.size(); ++i)
    if (other[i] == "--average") other[i + 1] = "2";
  other.push_back("--resume");
  EXPECT_NE(run(other, &log), 0);
  EXPECT_NE(log.find("average"), std::string::npos) << log;

  std::vector<std::string> args = capture_args("yuyv", out, "yuyv", 0);
  args.push_back("--resume");
  ASSERT_EQ(run(args, &log), 0) << log;
  EXPECT_NE(log.find("resuming:"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(work_folder(out)));
  expect_same_images(ref, out);
  auto s = wtex::load_session(out);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->calibration["capture"]["resumes"].size(), 1u);
}

TEST(CaptureInterruption, SigkillLeavesAResumableCapture) {
  const fs::path ref = reference();
  const fs::path out = scratch() / "sigkill";
  std::string log;
  const int status = interrupt_capture(out, SIGKILL, &log);
  ASSERT_TRUE(WIFSIGNALED(status)) << log;
  EXPECT_FALSE(fs::exists(out));
  ASSERT_TRUE(fs::exists(work_folder(out) / "capture.json"));
  std::vector<std::string> args = capture_args("yuyv", out, "yuyv", 0);
  args.push_back("--resume");
  ASSERT_EQ(run(args, &log), 0) << log;
  expect_same_images(ref, out);
}

TEST(CaptureInterruption, RestartDiscardsTheInterruptedCapture) {
  const fs::path out = scratch() / "restart";
  std::string log;
  interrupt_capture(out, SIGINT, &log);
  ASSERT_TRUE(fs::exists(work_folder(out)));
  std::vector<std::string> args = capture_args("yuyv", out, "yuyv", 0);
  args.push_back("--restart");
  ASSERT_EQ(run(args, &log), 0) << log;
  expect_same_images(reference(), out);
  auto s = wtex::load_session(out);
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE(s->calibration["capture"]["resumes"].empty());
}
