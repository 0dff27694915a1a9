// wtex-view --at / --sweep / --light-azimuth and --frame-budget-ms end to
// end: the frames and timings they write, and bad input (clear error naming
// the problem, exit 1, no output file).
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/image/image_io.h"
#include "runtime_test_util.h"

namespace {
using runtime_test::bin;
using runtime_test::run;
using runtime_test::scratch;
namespace fs = std::filesystem;

std::string view_cmd() {
  runtime_test::select_lavapipe();
  return bin("wtex-view").string() + " --validation " + runtime_test::sphere_container().string() + " --headless ";
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

TEST(WtexViewAxes, SweepWritesOneFramePerPositionAndAtMatchesTheSweepFrame) {
  const fs::path out = scratch() / "sweep.png", at = scratch() / "at_90.png";
  std::string log;
  ASSERT_EQ(run(view_cmd() + "--out " + out.string() + " --view-index 2 --sweep turntable_deg --frames 4 --width 64 "
                    "--height 64",
                &log),
            0)
      << log;
  // Frame 1 of a 4-frame sweep over the 360° period sits at 90°.
  ASSERT_EQ(run(view_cmd() + "--out " + at.string() + " --view-index 2 --at turntable_deg=90 --width 64 --height 64",
                &log),
            0)
      << log;
  auto a = wtex::read_image(scratch() / "sweep_0001.png", wtex::TransferFunction::Linear);
  auto b = wtex::read_image(at, wtex::TransferFunction::Linear);
  auto c = wtex::read_image(scratch() / "sweep_0000.png", wtex::TransferFunction::Linear);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(a->data, b->data);
  EXPECT_NE(a->data, c->data) << "the residual of another turntable step";
  EXPECT_TRUE(fs::exists(scratch() / "sweep_0003.png"));
}

TEST(WtexViewAxes, BadAxisOptionsFailWithoutOutput) {
  const fs::path out = scratch() / "bad_axis.png";
  struct Case {
    std::string args, message;
  };
  for (const Case& c : {Case{"--at nope=1", "no sampling axis named 'nope' (the container has: turntable_deg)"},
                        Case{"--at turntable_deg", "is not NAME=VALUE"},
                        Case{"--light-azimuth 30", "no light axis named *azimuth* (light axes: none)"},
                        Case{"--frames 3 --sweep nope", "--sweep: no sampling axis named 'nope'"},
                        Case{"--frame-budget-ms -1", "--frame-budget-ms must be 0 (off) or a positive number"}}) {
    std::string log;
    EXPECT_EQ(run(view_cmd() + "--out " + out.string() + " " + c.args, &log), 1) << c.args << ": " << log;
    EXPECT_NE(log.find(c.message), std::string::npos) << c.args << ": " << log;
    EXPECT_FALSE(fs::exists(out)) << c.args;
    EXPECT_FALSE(fs::exists(scratch() / "bad_axis_0000.png")) << c.args;
  }
}

// A 4-frame orbit at 1280x960 with an 8 ms budget, then 1 frame without
// movement: the governor renders the orbit below full resolution, those
// frames draw faster than the full-resolution first one, and the first
// frame after the movement is at full resolution again.
TEST(WtexViewGovernor, OrbitUnderBudgetScalesDownAndRefinesWhenStill) {
  const fs::path out = scratch() / "gov.png", t8 = scratch() / "gov8.json", t0 = scratch() / "gov0.json";
  const std::string common = "--width 1280 --height 960 --frames 4 --settle-frames 1 --out " + out.string();
  std::string log;
  ASSERT_EQ(run(view_cmd() + common + " --frame-budget-ms 8 --timings " + t8.string(), &log), 0) << log;
  // --force: the same frame files as the run before (only the timings are read).
  ASSERT_EQ(run(view_cmd() + common + " --frame-budget-ms 0 --force --timings " + t0.string(), &log), 0) << log;
  const nlohmann::json on = read_json(t8), off = read_json(t0);
  const auto scales = on["resolution_scale"].get<std::vector<double>>();
  const auto draw = on["draw_ms"].get<std::vector<double>>();
  ASSERT_EQ(scales.size(), 5u);
  EXPECT_EQ(scales[0], 1.0) << "nothing measured before the first frame";
  std::printf("[ govern ] scale / draw ms:");
  for (size_t i = 0; i < scales.size(); ++i) std::printf(" %.2f/%.1f", scales[i], draw[i]);
  std::printf("\n");
  size_t scaled = 0;
  for (size_t i = 1; i < 4; ++i)
    if (scales[i] < 1.0) {
      ++scaled;
      EXPECT_LT(draw[i], draw[0]) << "frame " << i << " at scale " << scales[i];
    }
  EXPECT_GE(scaled, 2u) << "the orbit frames after the first are below full resolution";
  EXPECT_EQ(scales[4], 1.0) << "full resolution on the first frame without movement";
  for (double s : off["resolution_scale"].get<std::vector<double>>()) EXPECT_EQ(s, 1.0);
  // The output keeps its size whatever the scale.
  auto f = wtex::read_image(scratch() / "gov_0002.png", wtex::TransferFunction::Srgb);
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f->width, 1280);
  EXPECT_EQ(f->height, 960);
}

}  // namespace
