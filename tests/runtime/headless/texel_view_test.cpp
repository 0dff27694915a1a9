// wtex-view --headless on a texel-session container (one 16x16 patch under
// light × view angles): the frame is the patch at the requested point, and
// it matches wtex-eval's CPU decode of the same point (decoded.exr of
// --at-images) on a grid point and between grid points. The session is
// oren-nayar-4d.json shrunk to 4 × 3 × 4 × 3 angles.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/image/image_io.h"
#include "runtime_test_util.h"

namespace {
namespace fs = std::filesystem;
using runtime_test::bin;
using runtime_test::run;
using runtime_test::scratch;

using runtime_test::texel_container;

// The GPU frame of the patch at `at` against wtex-eval's decoded patch there.
double psnr_against_eval(const std::string& at, const std::string& name) {
  runtime_test::select_lavapipe();
  const fs::path c = texel_container(), session = c.parent_path() / "session";
  const fs::path frame = scratch() / (name + ".exr"), images = scratch() / (name + "_eval");
  std::string log;
  EXPECT_EQ(run(bin("wtex-view").string() + " --validation " + c.string() + " --headless --out " + frame.string() +
                    " --frame-format float --width 16 --height 16 --at " + at,
                &log),
            0)
      << log;
  EXPECT_EQ(run(bin("wtex-eval").string() + " " + c.string() + " " + session.string() + " --at " + at +
                    " --at-images " + images.string(),
                &log),
            0)
      << log;
  auto gpu = wtex::read_image(frame, wtex::TransferFunction::Linear);
  auto cpu = wtex::read_image(images / "decoded.exr", wtex::TransferFunction::Linear);
  EXPECT_TRUE(gpu.ok() && cpu.ok());
  if (!gpu.ok() || !cpu.ok()) return 0;
  EXPECT_EQ(gpu->width, 16);
  EXPECT_GE(cpu->width, 16);
  double se = 0, peak = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      for (int k = 0; k < 3; ++k) {
        se += std::pow(double(gpu->at(x, y, k)) - cpu->at(x, y, k), 2);
        peak = std::max(peak, double(cpu->at(x, y, k)));
      }
  EXPECT_GT(peak, 0.05) << "the patch is lit";
  const double mse = se / (16.0 * 16 * 3);
  return mse > 0 ? 10 * std::log10(1.0 / mse) : 200.0;
}

TEST(TexelView, PatchMatchesWtexEvalOnAndBetweenGridPoints) {
  const double on = psnr_against_eval("light_azimuth=180,light_zenith=35,view_azimuth=90,view_zenith=10", "texel_on");
  const double between =
      psnr_against_eval("light_azimuth=200,light_zenith=47,view_azimuth=315,view_zenith=30", "texel_between");
  std::printf("[ texel  ] %.1f dB on a grid point, %.1f dB between grid points vs wtex-eval\n", on, between);
  EXPECT_GE(on, 50.0);
  EXPECT_GE(between, 50.0);
}

TEST(TexelView, LightMovesThePatchAndCameraOptionsAreRefused) {
  runtime_test::select_lavapipe();
  const fs::path c = texel_container();
  const std::string view = bin("wtex-view").string() + " --validation " + c.string() + " --headless --width 16 --height 16 ";
  std::string log;
  ASSERT_EQ(run(view + "--out " + (scratch() / "tl_a.exr").string() + " --light-azimuth 0 --light-zenith 10", &log), 0)
      << log;
  ASSERT_EQ(run(view + "--out " + (scratch() / "tl_b.exr").string() + " --light-azimuth 180 --light-zenith 60", &log), 0)
      << log;
  auto a = wtex::read_image(scratch() / "tl_a.exr", wtex::TransferFunction::Linear);
  auto b = wtex::read_image(scratch() / "tl_b.exr", wtex::TransferFunction::Linear);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NE(a->data, b->data);
  const fs::path bad = scratch() / "tl_bad.png";
  EXPECT_EQ(run(view + "--out " + bad.string() + " --view-index 0", &log), 1);
  EXPECT_NE(log.find("a texel-session container has no camera"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(bad));
}

}  // namespace
