// Whole frames: YUYV rows read at the driver's bytesperline, MJPG decoded by
// libjpeg-turbo to planes and converted with the same Y'CbCr step.
#include <gtest/gtest.h>
#include <linux/videodev2.h>

#include "capture/frame_decoder.h"
#include "tests/capture/capture_patterns.h"

using namespace wtex::capture;
using namespace capture_test;

namespace {

FrameFormat yuyv_format(uint32_t stride) {
  FrameFormat f;
  f.fourcc = V4L2_PIX_FMT_YUYV;
  f.width = kWidth;
  f.height = kHeight;
  f.bytesperline = stride;
  f.sizeimage = stride * kHeight;
  f.colorspace = V4L2_COLORSPACE_SRGB;
  return f;
}

FrameFormat mjpg_format() {
  FrameFormat f;
  f.fourcc = V4L2_PIX_FMT_MJPEG;
  f.width = kWidth;
  f.height = kHeight;
  f.sizeimage = kWidth * kHeight * 2;
  f.colorspace = V4L2_COLORSPACE_SRGB;
  return f;
}

}  // namespace

TEST(FrameDecoder, YuyvBarsHonourBytesperline) {
  auto dec = FrameDecoder::create(yuyv_format(kStride));
  ASSERT_TRUE(dec.ok()) << dec.error().message();
  const auto frame = yuyv_bars(kBars601, 0);
  auto img = dec->decode(frame.data(), frame.size(), "bars");
  ASSERT_TRUE(img.ok()) << img.error().message();
  ASSERT_EQ(img->width, kWidth);
  ASSERT_EQ(img->height, kHeight);
  for (int y : {0, 17, kHeight - 1})
    for (int x = 0; x < kWidth; ++x) {
      const Rgb& want = kBarsRgb[static_cast<size_t>(x / 8)];
      EXPECT_NEAR(img->at(x, y, 0), want.r, 0.008) << x << "," << y;
      EXPECT_NEAR(img->at(x, y, 1), want.g, 0.008) << x << "," << y;
      EXPECT_NEAR(img->at(x, y, 2), want.b, 0.008) << x << "," << y;
    }
  // The same pixels without padding decode identically: the stride, not the
  // width, decides where a row starts.
  auto tight = FrameDecoder::create(yuyv_format(kWidth * 2));
  ASSERT_TRUE(tight.ok());
  const auto packed = yuyv_bars(kBars601, 0, kWidth * 2);
  auto img2 = tight->decode(packed.data(), packed.size(), "packed");
  ASSERT_TRUE(img2.ok());
  EXPECT_EQ(img->data, img2->data);
}

TEST(FrameDecoder, YuyvShortBufferIsTruncated) {
  auto dec = FrameDecoder::create(yuyv_format(kStride));
  ASSERT_TRUE(dec.ok());
  const auto frame = yuyv_bars(kBars601, 0);
  auto img = dec->decode(frame.data(), frame.size() - kStride, "short frame");
  ASSERT_FALSE(img.ok());
  EXPECT_EQ(img.error().code(), wtex::ErrorCode::Truncated);
  EXPECT_NE(img.error().message().find("short frame"), std::string::npos);
}

TEST(FrameDecoder, BadStrideIsRefusedBeforeDecoding) {
  auto dec = FrameDecoder::create(yuyv_format(kWidth));  // one byte per pixel: impossible for YUYV
  ASSERT_FALSE(dec.ok());
  EXPECT_NE(dec.error().message().find("bytesperline"), std::string::npos);
}

TEST(FrameDecoder, UnsupportedPixelFormat) {
  FrameFormat f = yuyv_format(kStride);
  f.fourcc = V4L2_PIX_FMT_NV12;
  auto dec = FrameDecoder::create(f);
  ASSERT_FALSE(dec.ok());
  EXPECT_EQ(dec.error().code(), wtex::ErrorCode::Unsupported);
  EXPECT_NE(dec.error().message().find("NV12"), std::string::npos);
}

TEST(FrameDecoder, MjpegBlocksDecodeToTheirColours) {
  auto dec = FrameDecoder::create(mjpg_format());
  ASSERT_TRUE(dec.ok());
  EXPECT_EQ(dec->encoding().range, YcbcrRange::Full);
  for (int subsamp : {TJSAMP_444, TJSAMP_422, TJSAMP_420}) {
    const auto jpeg = jpeg_from_rgb(rgb_blocks(1.0), subsamp, 95);
    auto img = dec->decode(jpeg.data(), jpeg.size(), "blocks");
    ASSERT_TRUE(img.ok()) << img.error().message();
    for (int b = 0; b < 12; ++b) {
      // Block centres: flat 8x8 DCT blocks whose chroma is not mixed with a neighbour's.
      const int x = (b % 4) * 16 + 8, y = (b / 4) * 16 + 8;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(img->at(x, y, c) * 255.0, kBlocks[static_cast<size_t>(b)][static_cast<size_t>(c)], 3.0)
            << "subsampling " << subsamp << " block " << b << " channel " << c;
    }
  }
}

TEST(FrameDecoder, MjpegWithoutHuffmanTablesDecodesLikeTheFullFrame) {
  // UVC cameras often leave out DHT (MJPG as in AVI1); libjpeg-turbo then
  // uses the standard tables, which are the ones the encoder used.
  auto dec = FrameDecoder::create(mjpg_format());
  ASSERT_TRUE(dec.ok());
  const auto jpeg = jpeg_from_rgb(rgb_blocks(1.0));
  const auto stripped = strip_dht(jpeg);
  ASSERT_LT(stripped.size(), jpeg.size());
  auto a = dec->decode(jpeg.data(), jpeg.size(), "full");
  auto b = dec->decode(stripped.data(), stripped.size(), "no DHT");
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(b.ok()) << b.error().message();
  EXPECT_EQ(a->data, b->data);
}

TEST(FrameDecoder, CorruptOrMisSizedMjpegIsInvalidData) {
  auto dec = FrameDecoder::create(mjpg_format());
  ASSERT_TRUE(dec.ok());
  const auto jpeg = jpeg_from_rgb(rgb_blocks(1.0));
  auto cut = dec->decode(jpeg.data(), jpeg.size() / 2, "cut frame");
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(cut.error().code(), wtex::ErrorCode::InvalidData);
  const std::vector<uint8_t> junk(100, 0x42);
  auto bad = dec->decode(junk.data(), junk.size(), "junk");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code(), wtex::ErrorCode::InvalidData);
  FrameFormat small = mjpg_format();
  small.width = 32;
  auto dec2 = FrameDecoder::create(small);
  ASSERT_TRUE(dec2.ok());
  auto wrong = dec2->decode(jpeg.data(), jpeg.size(), "big frame");
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error().message().find("64x48"), std::string::npos);
}
