// The replay source: frames picked by shot label, recorded controls reported
// as applied, bad recordings refused with the file and field.
#include <gtest/gtest.h>
#include <linux/videodev2.h>

#include <filesystem>
#include <fstream>

#include "capture/frame_averaging.h"
#include "capture/replay_source.h"
#include "tests/capture/capture_patterns.h"
#include "tests/support/program_runner.h"

using namespace wtex::capture;
namespace fs = std::filesystem;

namespace {

const fs::path kYuyv = fs::path(WTEX_SOURCE_DIR) / "tests/data/capture/yuyv";

fs::path scratch(const std::string& name) {
  const fs::path p = wtex_test::process_scratch("wtex_capture_replay") / name;
  fs::create_directories(p);
  return p;
}

}  // namespace

TEST(Replay, PicksFramesByShotAndCyclesThem) {
  auto src = ReplaySource::open(kYuyv);
  ASSERT_TRUE(src.ok()) << src.error().message();
  const auto hi = capture_test::yuyv_bars(capture_test::kBars601, +2);
  const auto lo = capture_test::yuyv_bars(capture_test::kBars601, -2);
  ShotLabel s;
  s.view = 3;
  s.polarizer_deg = 0;
  (*src)->set_shot(s);
  auto a = (*src)->next_frame(), b = (*src)->next_frame(), c = (*src)->next_frame();
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(*a, hi);
  EXPECT_EQ(*b, lo);
  EXPECT_EQ(*c, hi);
  s.dark = true;
  (*src)->set_shot(s);
  auto d = (*src)->next_frame();
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(*d, capture_test::yuyv_flat({20, 128, 128}));
  s.dark = false;
  s.polarizer_deg = 45;  // no frame recorded at 45 degrees
  (*src)->set_shot(s);
  auto none = (*src)->next_frame();
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message().find("polarizer 45"), std::string::npos);
}

TEST(Replay, ReportsTheRecordedExposure) {
  auto src = ReplaySource::open(kYuyv);
  ASSERT_TRUE(src.ok());
  ControlRequest req;
  req.exposure_us = 5000;
  auto applied = (*src)->apply_controls(req);
  ASSERT_TRUE(applied.ok());
  ASSERT_TRUE(applied->exposure_seconds.has_value());
  EXPECT_DOUBLE_EQ(*applied->exposure_seconds, 0.01);
  ASSERT_EQ(applied->warnings.size(), 1u);  // asked 5000 us, recorded 10000 us
}

TEST(Replay, AveragingDiscardsThenAveragesInLinearLight) {
  auto src = ReplaySource::open(kYuyv);
  ASSERT_TRUE(src.ok());
  auto dec = FrameDecoder::create((*src)->format());
  ASSERT_TRUE(dec.ok());
  ShotLabel s;
  s.view = 0;
  s.polarizer_deg = 0;
  (*src)->set_shot(s);
  const ResponseCurve srgb = ResponseCurve::srgb();
  // Discard 1 (hi), then average lo, hi, lo: (2 lo + hi) / 3.
  auto avg = average_frames(**src, *dec, srgb, 1, 3, "shot");
  ASSERT_TRUE(avg.ok()) << avg.error().message();
  EXPECT_EQ(avg->frames, 3);
  EXPECT_EQ((*src)->frames_delivered(), 4u);
  const double hi = srgb.to_linear(0, (182.0f - 16.0f) / 219.0f), lo = srgb.to_linear(0, (178.0f - 16.0f) / 219.0f);
  EXPECT_NEAR(avg->image.at(3, 5, 0), (2 * lo + hi) / 3, 2e-6);  // the white bar
  // The black bar: lo frames (Y = 14) clamp to 0, the hi frame (Y = 18) does not.
  EXPECT_NEAR(avg->image.at(60, 5, 1), srgb.to_linear(1, 2.0f / 219.0f) / 3, 1e-7);
}

TEST(Replay, UnsupportedFormatIsRefusedAtOpen) {
  const fs::path dir = scratch("nv12");
  std::ofstream(dir / "f.raw") << std::string(64 * 48 * 3 / 2, '\x10');
  std::ofstream(dir / "recording.json") << R"({"schema": {"name": "wavetex-raw-recording", "version": 1},
    "format": {"fourcc": "NV12", "width": 64, "height": 48, "bytesperline": 64, "sizeimage": 4608},
    "frames": [{"file": "f.raw"}]})";
  auto src = ReplaySource::open(dir);
  ASSERT_FALSE(src.ok());
  EXPECT_EQ(src.error().code(), wtex::ErrorCode::Unsupported);
  EXPECT_NE(src.error().message().find("'NV12'"), std::string::npos) << src.error().message();
}

TEST(Replay, FrameLargerThanSizeimageIsRefused) {
  const fs::path dir = scratch("big");
  std::ofstream(dir / "f.yuyv") << std::string(7681, '\x10');
  std::ofstream(dir / "recording.json") << R"({"schema": {"name": "wavetex-raw-recording", "version": 1},
    "format": {"fourcc": "YUYV", "width": 64, "height": 48, "bytesperline": 160, "sizeimage": 7680},
    "frames": [{"file": "f.yuyv"}]})";
  auto src = ReplaySource::open(dir);
  ASSERT_FALSE(src.ok());
  EXPECT_NE(src.error().message().find("frames[0]"), std::string::npos) << src.error().message();
}

TEST(Replay, RecordingWriterRoundTrips) {
  const fs::path dir = scratch("roundtrip");
  auto src = ReplaySource::open(kYuyv);
  ASSERT_TRUE(src.ok());
  RecordedFrame f{"x.yuyv", {}, true, capture_test::yuyv_flat({100, 90, 160})};
  f.label.view = 2;
  f.label.polarizer_deg = 90;
  ASSERT_TRUE(write_recording(dir, (*src)->format(), {f}, nullptr, nullptr).ok());
  auto back = ReplaySource::open(dir);
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ((*back)->format().bytesperline, 160u);
  ShotLabel s;
  s.view = 2;
  s.polarizer_deg = 90;
  (*back)->set_shot(s);
  auto frame = (*back)->next_frame();
  ASSERT_TRUE(frame.ok());
  EXPECT_EQ(*frame, f.bytes);
  s.view = 1;  // labelled with view 2 only
  (*back)->set_shot(s);
  EXPECT_FALSE((*back)->next_frame().ok());
}
