// Y'CbCr -> R'G'B' against published code values (75% colour bars in
// BT.601 and BT.709, limited range), and the rules that pick the matrix and
// range from the driver's colour-encoding fields.
#include <gtest/gtest.h>
#include <linux/videodev2.h>

#include "capture/ycbcr.h"
#include "tests/capture/capture_patterns.h"

using namespace wtex::capture;
using namespace capture_test;

namespace {

// Half a code of rounding in Y (1/219) and in Cb/Cr (up to 1.86 x 1/224 after
// the matrix), with margin.
constexpr double kBarTolerance = 0.008;

YcbcrEncoding encoding(YcbcrMatrix m, YcbcrRange r) {
  YcbcrEncoding e;
  e.matrix = m;
  e.range = r;
  return e;
}

void expect_bars(const std::array<Ycc, 8>& codes, const YcbcrToRgb& conv, double tol) {
  for (size_t i = 0; i < codes.size(); ++i) {
    float rgb[3];
    conv.convert(codes[i].y, codes[i].cb, codes[i].cr, rgb);
    EXPECT_NEAR(rgb[0], kBarsRgb[i].r, tol) << "bar " << i;
    EXPECT_NEAR(rgb[1], kBarsRgb[i].g, tol) << "bar " << i;
    EXPECT_NEAR(rgb[2], kBarsRgb[i].b, tol) << "bar " << i;
  }
}

}  // namespace

TEST(Ycbcr, Bt601LimitedRangeBarsDecodeToTheirColours) {
  expect_bars(kBars601, YcbcrToRgb(encoding(YcbcrMatrix::Bt601, YcbcrRange::Limited)), kBarTolerance);
}

TEST(Ycbcr, Bt709LimitedRangeBarsDecodeToTheirColours) {
  expect_bars(kBars709, YcbcrToRgb(encoding(YcbcrMatrix::Bt709, YcbcrRange::Limited)), kBarTolerance);
}

TEST(Ycbcr, TheWrongMatrixGivesVisiblyWrongColours) {
  // BT.601 yellow read with the BT.709 matrix: blue goes far below zero and
  // red/green drift, which is why the driver's ycbcr_enc field matters.
  const YcbcrToRgb wrong(encoding(YcbcrMatrix::Bt709, YcbcrRange::Limited));
  float rgb[3];
  wrong.convert(kBars601[1].y, kBars601[1].cb, kBars601[1].cr, rgb);
  EXPECT_GT(std::fabs(rgb[1] - 0.75), 0.03);
}

TEST(Ycbcr, RangeEndpoints) {
  const YcbcrToRgb lim(encoding(YcbcrMatrix::Bt601, YcbcrRange::Limited));
  const YcbcrToRgb full(encoding(YcbcrMatrix::Bt601, YcbcrRange::Full));
  float rgb[3];
  lim.convert(16, 128, 128, rgb);
  EXPECT_NEAR(rgb[0], 0.0, 1e-6);
  lim.convert(235, 128, 128, rgb);
  EXPECT_NEAR(rgb[1], 1.0, 1e-6);
  // Limited-range headroom above 235 is kept (not clamped) for the linearizer to see.
  lim.convert(254, 128, 128, rgb);
  EXPECT_GT(rgb[2], 1.05);
  full.convert(255, 128, 128, rgb);
  EXPECT_NEAR(rgb[0], 1.0, 1e-6);
  full.convert(0, 128, 128, rgb);
  EXPECT_NEAR(rgb[2], 0.0, 1e-6);
  // JFIF red: R = Y + 1.402 (Cr - 128).
  full.convert(100, 128, 200, rgb);
  EXPECT_NEAR(rgb[0] * 255.0, 100 + 1.402 * 72, 0.01);
  EXPECT_NEAR(rgb[1] * 255.0, 100 - 0.714136 * 72, 0.01);
}

TEST(Ycbcr, EncodingFollowsTheDriverFields) {
  FrameFormat f;
  f.fourcc = V4L2_PIX_FMT_YUYV;
  f.colorspace = V4L2_COLORSPACE_SRGB;  // what uvcvideo reports for webcams
  auto e = resolve_ycbcr_encoding(f);
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(e->matrix, YcbcrMatrix::Bt601);
  EXPECT_EQ(e->range, YcbcrRange::Limited);

  f.colorspace = V4L2_COLORSPACE_REC709;
  e = resolve_ycbcr_encoding(f);
  EXPECT_EQ(e->matrix, YcbcrMatrix::Bt709);
  EXPECT_EQ(e->range, YcbcrRange::Limited);

  f.colorspace = V4L2_COLORSPACE_SRGB;
  f.ycbcr_enc = V4L2_YCBCR_ENC_709;
  f.quantization = V4L2_QUANTIZATION_FULL_RANGE;
  e = resolve_ycbcr_encoding(f);
  EXPECT_EQ(e->matrix, YcbcrMatrix::Bt709);
  EXPECT_EQ(e->range, YcbcrRange::Full);

  f = FrameFormat{};
  f.fourcc = V4L2_PIX_FMT_YUYV;
  f.colorspace = V4L2_COLORSPACE_JPEG;
  e = resolve_ycbcr_encoding(f);
  EXPECT_EQ(e->matrix, YcbcrMatrix::Bt601);
  EXPECT_EQ(e->range, YcbcrRange::Full);

  // MJPG: JFIF full range unless the driver states otherwise.
  f = FrameFormat{};
  f.fourcc = V4L2_PIX_FMT_MJPEG;
  f.colorspace = V4L2_COLORSPACE_SRGB;
  e = resolve_ycbcr_encoding(f);
  EXPECT_EQ(e->matrix, YcbcrMatrix::Bt601);
  EXPECT_EQ(e->range, YcbcrRange::Full);
  f.quantization = V4L2_QUANTIZATION_LIM_RANGE;
  e = resolve_ycbcr_encoding(f);
  EXPECT_EQ(e->range, YcbcrRange::Limited);

  f.ycbcr_enc = V4L2_YCBCR_ENC_BT2020;
  e = resolve_ycbcr_encoding(f);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().code(), wtex::ErrorCode::Unsupported);
}
