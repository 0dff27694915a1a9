// wtex-view end to end: outputs, timings, and bad input (clear error,
// non-zero exit, no output file).
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "runtime_test_util.h"
#include "tests/support/dead_pid.h"

namespace {
using runtime_test::bin;
using runtime_test::fs::path;
using runtime_test::run;
using runtime_test::scratch;

std::string view_cmd() {
  runtime_test::select_lavapipe();
  return bin("wtex-view").string() + " --validation ";
}

TEST(WtexView, WritesPngAndTimingsWithoutValidationMessages) {
  const path out = scratch() / "cli_view5.png", timings = scratch() / "cli_t.json";
  std::string log;
  ASSERT_EQ(run(view_cmd() + runtime_test::sphere_container().string() + " --headless --out " + out.string() +
                    " --view-index 5 --timings " + timings.string(),
                &log),
            0)
      << log;
  EXPECT_GT(std::filesystem::file_size(out), 100u);
  std::ifstream in(timings);
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* k : {"device", "decode_ms_median", "draw_ms_median", "frame_ms_median", "validation_messages"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["validation_messages"].get<int>(), 0);
  EXPECT_TRUE(j["validation"].get<bool>());
  EXPECT_GT(j["decode_ms_median"].get<double>(), 0.0);
  EXPECT_NE(j["device"].get<std::string>().find("llvmpipe"), std::string::npos);
  EXPECT_EQ(j["frame_format"].get<std::string>(), "half");
  EXPECT_EQ(j["schema"]["name"], "wtex-view-timings");
  EXPECT_EQ(j["tool"]["name"], "wtex-view");
  EXPECT_TRUE(j.contains("decode_path"));
}

TEST(WtexView, StagedFrameOfAKilledRunIsRemoved) {
  // A SIGKILL between staging a frame and renaming it leaves
  // ".<name>.pending-<pid>.png"; the next render of that name removes it.
  const path out = scratch() / "cli_restaged.png";
  const path stale = scratch() / (".cli_restaged.pending-" + std::to_string(wtex_test::dead_pid()) + ".png");
  std::ofstream(stale) << "half a frame";
  std::string log;
  ASSERT_EQ(run(view_cmd() + runtime_test::sphere_container().string() + " --headless --out " + out.string() +
                    " --view-index 2",
                &log),
            0)
      << log;
  EXPECT_TRUE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(stale)) << "the killed run's staged frame is still there";
}

TEST(WtexView, OrbitFramesToExr) {
  const path out = scratch() / "orbit.exr";
  std::string log;
  ASSERT_EQ(run(view_cmd() + runtime_test::sphere_container().string() + " --headless --out " + out.string() +
                    " --frames 3 --width 64 --height 48 --mode residual --budget 0.5",
                &log),
            0)
      << log;
  for (const char* f : {"orbit_0000.exr", "orbit_0001.exr", "orbit_0002.exr"})
    EXPECT_TRUE(std::filesystem::exists(scratch() / f)) << f;
  EXPECT_FALSE(std::filesystem::exists(out));
}

void expect_clean_failure(const std::string& args, const path& out, const std::string& expect_in_message,
                          const std::string& env = "") {
  std::string log;
  const int rc = run(env + view_cmd() + args + " --headless --out " + out.string(), &log);
  EXPECT_NE(rc, 0) << log;
  EXPECT_LT(rc, 128) << "crashed: " << log;
  EXPECT_NE(log.find(expect_in_message), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(out)) << "partial output left behind";
  // No temp file of the atomic writer either.
  if (std::filesystem::is_directory(out.parent_path())) {
    for (const auto& e : std::filesystem::directory_iterator(out.parent_path())) {
      EXPECT_EQ(e.path().filename().string().find(out.filename().string() + "."), std::string::npos) << e.path();
    }
  }
}

TEST(WtexView, LightOverride) {
  const path out = scratch() / "light0.png";
  std::string log;
  ASSERT_EQ(run(view_cmd() + runtime_test::sphere_container().string() + " --headless --out " + out.string() +
                    " --view-index 2 --light 0",
                &log),
            0)
      << log;
  EXPECT_TRUE(std::filesystem::exists(out));
  expect_clean_failure(runtime_test::sphere_container().string() + " --view-index 2 --light 7", scratch() / "l7.png",
                       "light 7");
  // The shaders hold at most 8 lights: a ninth is refused, not dropped.
  std::string nine;
  for (int i = 0; i < 9; ++i) nine += " --light 0";
  expect_clean_failure(runtime_test::sphere_container().string() + " --view-index 2" + nine, scratch() / "l9.png",
                       "at most 8");
}

TEST(WtexView, MissingFile) {
  const path out = scratch() / "missing_out.png";
  expect_clean_failure((scratch() / "no_such.wtex").string(), out, "no_such.wtex");
}

TEST(WtexView, CorruptContainer) {
  const path bad = scratch() / "corrupt.wtex", out = scratch() / "corrupt_out.png";
  std::filesystem::copy_file(runtime_test::sphere_container(), bad, std::filesystem::copy_options::overwrite_existing);
  {
    std::fstream f(bad, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(std::filesystem::file_size(bad) / 2));
    const char junk[8] = {'\x5a', '\x5a', '\x5a', '\x5a', '\x5a', '\x5a', '\x5a', '\x5a'};
    f.write(junk, sizeof(junk));
  }
  expect_clean_failure(bad.string(), out, "corrupt.wtex");
}

TEST(WtexView, TruncatedContainer) {
  const path bad = scratch() / "truncated.wtex", out = scratch() / "truncated_out.png";
  std::filesystem::copy_file(runtime_test::sphere_container(), bad, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(bad, 1000);
  expect_clean_failure(bad.string(), out, "truncated.wtex");
}

TEST(WtexView, NoVulkanDevice) {
  const path out = scratch() / "nodevice_out.png";
  expect_clean_failure(runtime_test::sphere_container().string(), out, "Vulkan", "VK_DRIVER_FILES=/nonexistent ");
}

TEST(WtexView, UnwritableOutputPath) {
  const path blocker = scratch() / "a_regular_file";
  std::ofstream(blocker) << "x";
  expect_clean_failure(runtime_test::sphere_container().string() + " --view-index 1", blocker / "out.png", "out.png");
}

TEST(WtexView, BadOptions) {
  const std::string c = runtime_test::sphere_container().string();
  expect_clean_failure(c + " --budget 0", scratch() / "b1.png", "--budget");
  expect_clean_failure(c + " --mode sparkle", scratch() / "b2.png", "sparkle");
  expect_clean_failure(c + " --frame-format quarter", scratch() / "b4.png", "--frame-format 'quarter'");
  expect_clean_failure(c + " --view-index 999", scratch() / "b3.png", "999");
  // 0 is not "the captured camera's size" (that is leaving it out).
  expect_clean_failure(c + " --width 0", scratch() / "b5.png", "--width");
  expect_clean_failure(c + " --height 0", scratch() / "b6.png", "--height");
  std::string log;
  EXPECT_NE(run(view_cmd() + c + " --headless --out " + (scratch() / "x.jpg").string(), &log), 0);
  EXPECT_NE(log.find("x.jpg"), std::string::npos) << log;
}

}  // namespace
