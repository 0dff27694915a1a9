// What a user sees when something is wrong: a message naming the problem, a
// non-zero exit, and neither a session nor a leftover work folder.
#include <gtest/gtest.h>

#include <unistd.h>

#include "capture/v4l2_source.h"
#include "capture_tool_util.h"

using namespace capture_tool;

namespace {

// Runs a capture that must fail and checks that it leaves nothing behind.
std::string expect_failure(std::vector<std::string> args, const fs::path& out) {
  std::string log;
  const int rc = run(args, &log);
  EXPECT_NE(rc, 0) << log;
  EXPECT_FALSE(fs::exists(out)) << "no session after a failure";
  EXPECT_FALSE(fs::exists(out.parent_path() / ("." + out.filename().string() + ".capture")))
      << "no work folder after a failure before the first image: " << log;
  return log;
}

// The same capture from a device instead of the replay.
std::vector<std::string> device_args(const fs::path& out, const std::string& device) {
  std::vector<std::string> args = capture_args("yuyv", out, "yuyv", 0);
  for (size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "--replay") {
      args[i] = "--device";
      args[i + 1] = device;
    }
  return args;
}

}  // namespace

TEST(CaptureErrors, MissingVideoDevice) {
  const fs::path out = scratch() / "err_nodev";
  const std::string log = expect_failure(device_args(out, "/dev/video97"), out);
  EXPECT_NE(log.find("/dev/video97: no such video device"), std::string::npos) << log;
  if (wtex::capture::list_video_nodes().empty()) {
    EXPECT_NE(log.find("no /dev/video* exists on this machine"), std::string::npos) << log;
  }
}

TEST(CaptureErrors, ListWithoutDevices) {
  if (!wtex::capture::list_video_nodes().empty()) GTEST_SKIP() << "this machine has /dev/video* nodes";
  std::string log;
  EXPECT_NE(wtex_test::run_program(capture_bin() + " --list", scratch(), &log), 0);
  EXPECT_NE(log.find("no V4L2 devices"), std::string::npos) << log;
}

TEST(CaptureErrors, NotACaptureDevice) {
  const fs::path out = scratch() / "err_null";
  const std::string log = expect_failure(device_args(out, "/dev/null"), out);
  EXPECT_NE(log.find("/dev/null: not a V4L2 device"), std::string::npos) << log;
}

TEST(CaptureErrors, UnsupportedFormat) {
  const fs::path out = scratch() / "err_format";
  std::vector<std::string> args = capture_args("yuyv", out, "yuyv", 0);
  for (size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "--format") args[i + 1] = "rgb24";
  std::string log = expect_failure(args, out);
  EXPECT_NE(log.find("only yuyv and mjpeg"), std::string::npos) << log;

  // A recording in a format the tool does not convert.
  const fs::path rec = scratch() / "nv12_recording";
  fs::create_directories(rec);
  std::ofstream(rec / "f.raw") << std::string(64 * 48 * 3 / 2, '\x10');
  std::ofstream(rec / "recording.json") << R"({"schema": {"name": "wavetex-raw-recording", "version": 1},
    "format": {"fourcc": "NV12", "width": 64, "height": 48, "bytesperline": 64, "sizeimage": 4608},
    "frames": [{"file": "f.raw"}]})";
  args = capture_args("yuyv", out, "yuyv", 0);
  for (size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "--replay") args[i + 1] = rec.string();
  log = expect_failure(args, out);
  EXPECT_NE(log.find("pixel format 'NV12' is not supported"), std::string::npos) << log;

  // Asking for MJPG from a YUYV recording.
  args = capture_args("yuyv", out, "mjpeg", 0);
  log = expect_failure(args, out);
  EXPECT_NE(log.find("holds 'YUYV' frames"), std::string::npos) << log;
}

TEST(CaptureErrors, UnwritableOutputFolder) {
  // Root ignores permission bits, so the always-unwritable cases are a
  // path through a regular file and a kernel file system; a read-only
  // folder is tried too when not root.
  const fs::path file = scratch() / "a_file";
  std::ofstream(file) << "x";
  std::vector<fs::path> outs = {file / "session", "/sys/wtex_capture_test/session"};
  const fs::path ro = scratch() / "read_only";
  if (::geteuid() != 0) {
    fs::create_directories(ro);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
    outs.push_back(ro / "session");
  }
  for (const fs::path& out : outs) {
    std::string log;
    EXPECT_NE(run(capture_args("yuyv", out, "yuyv", 0), &log), 0) << out;
    // Refused by the check of the output before the work (a path through
    // a file, a folder it cannot write in) or when the folder is created.
    const bool named = log.find("cannot create the capture folder") != std::string::npos ||
                       log.find(out.string() + ": " + out.parent_path().string() + " is not a folder") != std::string::npos ||
                       log.find("cannot write in") != std::string::npos;
    EXPECT_TRUE(named) << log;
    EXPECT_FALSE(fs::exists(out));
  }
  if (fs::exists(ro)) fs::permissions(ro, fs::perms::owner_all);
}

TEST(CaptureErrors, CalibrationOfAnotherSize) {
  const fs::path cal = scratch() / "cal_640.json";
  std::string text = read_text(scene().calibration);
  text.replace(text.find("\"width\": 64"), 11, "\"width\": 640");
  std::ofstream(cal) << text;
  const fs::path out = scratch() / "err_size";
  std::vector<std::string> args = capture_args("yuyv", out, "yuyv", 0);
  for (size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "--calibration") args[i + 1] = cal.string();
  const std::string log = expect_failure(args, out);
  EXPECT_NE(log.find("calibrated for 640x48 but the frames are 64x48"), std::string::npos) << log;
}

TEST(CaptureErrors, BadCalibrationFileNamesTheField) {
  const fs::path cal = scratch() / "cal_bad.json";
  std::string text = read_text(scene().calibration);
  text.replace(text.find("\"fx\": 60"), 8, "\"fx\": -60");
  std::ofstream(cal) << text;
  const fs::path out = scratch() / "err_cal";
  std::vector<std::string> args = capture_args("yuyv", out, "yuyv", 0);
  for (size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "--calibration") args[i + 1] = cal.string();
  std::string log;
  EXPECT_NE(run(args, &log), 0);
  EXPECT_NE(log.find(cal.string()), std::string::npos) << log;
  EXPECT_NE(log.find("fx"), std::string::npos) << log;
}

TEST(CaptureErrors, ExistingSessionIsNotOverwrittenUnlessAsked) {
  const fs::path out = scratch() / "existing";
  std::string log;
  ASSERT_EQ(run(capture_args("yuyv", out, "yuyv", 0), &log), 0) << log;
  EXPECT_NE(run(capture_args("yuyv", out, "yuyv", 0), &log), 0);
  EXPECT_NE(log.find("already exists"), std::string::npos) << log;
  std::vector<std::string> args = capture_args("yuyv", out, "yuyv", 0);
  args.push_back("--overwrite");
  EXPECT_EQ(run(args, &log), 0) << log;
  EXPECT_TRUE(fs::exists(out / "session.json"));
}

namespace {

// The capture arguments without --auto-advance: the operator is prompted.
std::vector<std::string> prompted_args(const fs::path& out) {
  std::vector<std::string> args = capture_args("yuyv", out, "yuyv", 0);
  args.resize(args.size() - 2);
  return args;
}

}  // namespace

TEST(CapturePrompts, OperatorAnswersEachStepWithEnter) {
  const fs::path out = scratch() / "prompted";
  std::string log;
  // Dark frame + 6 shots: seven answers.
  const int rc = wtex_test::run_program("printf '\\n\\n\\n\\n\\n\\n\\n' | " + join(prompted_args(out)), scratch(), &log);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find(">> cover the lens for the dark frame, then press Enter"), std::string::npos) << log;
  EXPECT_NE(log.find(">> uncover the lens; rotate the turntable to 0°; set the polarizer to 0°"), std::string::npos);
  EXPECT_NE(log.find(">> rotate the turntable to 10°, then press Enter"), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(out / "session.json"));
}

TEST(CapturePrompts, ClosedInputStopsWithAClearMessage) {
  const fs::path out = scratch() / "prompt_eof";
  // Two answers, then end of input: the dark frame and one shot are kept.
  std::string log;
  const int rc = wtex_test::run_program("printf '\\n\\n' | " + join(prompted_args(out)), scratch(), &log);
  EXPECT_NE(rc, 0);
  EXPECT_NE(log.find("standard input closed while waiting for the operator"), std::string::npos) << log;
  EXPECT_NE(log.find("--resume"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::exists(out.parent_path() / ".prompt_eof.capture" / "view_00_pol000.exr"));
}
