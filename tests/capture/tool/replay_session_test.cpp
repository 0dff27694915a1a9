// Recorded raw YUYV and MJPG frames through the whole path (replay source,
// decoding, linearization, averaging, dark subtraction, EXR, session.json)
// into a session that load_session accepts and wtex-encode encodes. Pixel
// values are checked against the conversion written out independently here
// (BT.601 limited-range for the YUYV bars, JFIF for MJPG, the sRGB curve).
#include <gtest/gtest.h>

#include <cmath>

#include "capture_tool_util.h"
#include "common/session/session_io.h"

using namespace capture_tool;

namespace {

double srgb_eotf(double v) {
  v = std::min(1.0, std::max(0.0, v));
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

// BT.601 limited range, 8-bit: R', G', B' of one code triple.
std::array<double, 3> bt601_limited(int y, int cb, int cr) {
  const double Y = (y - 16) / 219.0, Pb = (cb - 128) / 224.0, Pr = (cr - 128) / 224.0;
  return {Y + 1.402 * Pr, Y - 0.344136 * Pb - 0.714136 * Pr, Y + 1.772 * Pb};
}

fs::path captured(const std::string& kind, const std::string& format) {
  const fs::path out = scratch() / ("session_" + kind);
  if (fs::exists(out / "session.json")) return out;
  std::string log;
  const int rc = run(capture_args(kind, out, format, 0), &log);
  if (rc != 0) throw std::runtime_error("wtex-capture failed: " + log);
  return out;
}

void expect_encodes(const fs::path& session) {
  const fs::path out = session.parent_path() / (session.filename().string() + ".wtex");
  std::string log;
  const int rc = wtex_test::run_program(wtex_test::program("wtex-encode").string() + " " + session.string() + " -o " +
                                            out.string() + " -q --coefficients 200",
                                        scratch(), &log);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_GT(fs::file_size(out), 0u);
}

}  // namespace

TEST(CaptureReplay, YuyvRecordingBecomesAValidSession) {
  const fs::path dir = captured("yuyv", "yuyv");
  EXPECT_FALSE(fs::exists(dir.parent_path() / ".session_yuyv.capture")) << "the work folder is removed at the end";
  auto s = wtex::load_session(dir);
  ASSERT_TRUE(s.ok()) << s.error().message();
  ASSERT_EQ(s->images.size(), 6u);
  EXPECT_EQ(s->axes[0].values, (std::vector<double>{0, 10, 20}));
  EXPECT_FALSE(s->axes[0].periodic);
  EXPECT_DOUBLE_EQ(s->images[0].exposure, 0.01);  // the recording's 10000 us
  EXPECT_TRUE(fs::exists(dir / "dark.exr"));
  const auto& cap = s->calibration["capture"];
  EXPECT_EQ(cap["conversion"]["ycbcr_matrix"], "bt601");
  EXPECT_EQ(cap["conversion"]["ycbcr_range"], "limited");
  EXPECT_EQ(cap["format"]["bytesperline"], 160);
  EXPECT_EQ(cap["average"], 4);
  EXPECT_EQ(cap["controls"]["controls"][0]["name"], "exposure_us");
  EXPECT_EQ(cap["controls"]["controls"][0]["applied"], 10000);
  EXPECT_EQ(s->calibration["calibration_source"]["method"], "made up for the test");

  // Dark frame: flat Y = 20.
  const double dark = srgb_eotf(bt601_limited(20, 128, 128)[0]);
  for (size_t i = 0; i < s->images.size(); ++i) {
    auto img = wtex::load_session_image(*s, i);  // divided by the exposure
    ASSERT_TRUE(img.ok()) << img.error().message();
    const bool pol0 = s->images[i].polarizer_deg == 0;
    // White bar (x 0..7) and red bar (x 40..47), channel R. Polarizer 0
    // averages frames with luma +2 and -2 in linear light; 90 has luma -30.
    for (auto [x, bar] : {std::pair{3, 0}, std::pair{44, 5}}) {
      const int y0 = std::array<int, 8>{180, 162, 131, 112, 84, 65, 35, 16}[bar];
      const int cb = std::array<int, 8>{128, 44, 156, 72, 184, 100, 212, 128}[bar];
      const int cr = std::array<int, 8>{128, 142, 44, 58, 198, 212, 114, 128}[bar];
      const double want = pol0 ? 0.5 * (srgb_eotf(bt601_limited(y0 + 2, cb, cr)[0]) +
                                        srgb_eotf(bt601_limited(y0 - 2, cb, cr)[0]))
                               : srgb_eotf(bt601_limited(y0 - 30, cb, cr)[0]);
      EXPECT_NEAR(img->at(x, 20, 0), (want - dark) / 0.01, 1e-4 * (want / 0.01) + 1e-5)
          << s->images[i].file << " x " << x;
    }
  }
  expect_encodes(dir);
}

TEST(CaptureReplay, MjpegRecordingBecomesAValidSession) {
  const fs::path dir = captured("mjpeg", "mjpeg");
  auto s = wtex::load_session(dir);
  ASSERT_TRUE(s.ok()) << s.error().message();
  ASSERT_EQ(s->images.size(), 6u);
  const auto& cap = s->calibration["capture"];
  EXPECT_EQ(cap["conversion"]["ycbcr_range"], "full");
  EXPECT_EQ(cap["format"]["fourcc"], "MJPG");
  const double dark = srgb_eotf(5 / 255.0);
  // Block 1 (x 16..31, y 0..15) is R'G'B' (200, 40, 40); at polarizer 90 it is 0.6 of that.
  for (size_t i = 0; i < s->images.size(); ++i) {
    auto img = wtex::load_session_image(*s, i);
    ASSERT_TRUE(img.ok()) << img.error().message();
    const double scale = s->images[i].polarizer_deg == 0 ? 1.0 : 0.6;
    const double codes[3] = {200, 40, 40};
    for (int c = 0; c < 3; ++c) {
      const double code = std::floor(codes[c] * scale + 0.5);
      // Three codes of JPEG error, carried through the sRGB slope.
      const double want = srgb_eotf(code / 255.0) - dark;
      const double tol = (srgb_eotf((code + 3) / 255.0) - srgb_eotf(code / 255.0)) / 0.01;
      EXPECT_NEAR(img->at(24, 8, c), want / 0.01, tol) << s->images[i].file << " channel " << c;
    }
  }
  expect_encodes(dir);
}

TEST(CaptureReplay, RecordRawReplaysToTheSameSession) {
  // --record-raw saves every frame the capture took (discarded ones too);
  // replaying that recording with the same settings gives the same images.
  const fs::path first = captured("yuyv", "yuyv");
  const fs::path rec = scratch() / "rerecorded";
  const fs::path out1 = scratch() / "session_recorded";
  std::vector<std::string> args = capture_args("yuyv", out1, "yuyv", 0);
  args.push_back("--record-raw");
  args.push_back(rec.string());
  std::string log;
  ASSERT_EQ(run(args, &log), 0) << log;
  ASSERT_TRUE(fs::exists(rec / "recording.json"));
  const fs::path out2 = scratch() / "session_rereplayed";
  std::vector<std::string> again = capture_args("yuyv", out2, "yuyv", 0);
  for (size_t i = 0; i + 1 < again.size(); ++i)
    if (again[i] == "--replay") again[i + 1] = rec.string();
  ASSERT_EQ(run(again, &log), 0) << log;
  auto a = wtex::load_session(first), b = wtex::load_session(out2);
  ASSERT_TRUE(a.ok() && b.ok());
  for (size_t i = 0; i < a->images.size(); ++i) {
    auto ia = wtex::load_session_image(*a, i), ib = wtex::load_session_image(*b, i);
    ASSERT_TRUE(ia.ok() && ib.ok());
    EXPECT_EQ(ia->data, ib->data) << a->images[i].file;
  }
}
