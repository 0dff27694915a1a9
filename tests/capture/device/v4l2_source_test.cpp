// The real V4L2 source code against the fake device: negotiation, padded
// rows, mmap streaming with EINTR/EAGAIN, control read-back, discarding after
// a control change, and the errors a user sees.
#include <gtest/gtest.h>

#include "capture/frame_averaging.h"
#include "capture/v4l2_list.h"
#include "capture/v4l2_source.h"
#include "tests/capture/device/fake_v4l2_device.h"

using namespace wtex::capture;
using capture_test::FakeV4l2Device;

namespace {

V4l2Options options(uint32_t fourcc = V4L2_PIX_FMT_YUYV) {
  V4l2Options o;
  o.device = "/dev/fake-video0";
  o.fourcc = fourcc;
  o.width = 8;
  o.height = 4;
  return o;
}

}  // namespace

TEST(V4l2Source, NegotiatesAndStreamsPaddedFrames) {
  FakeV4l2Device dev;
  dev.eintr_waits = 2;
  dev.eagain_dqbufs = 3;
  {
    auto src = V4l2Source::open(options(), dev);
    ASSERT_TRUE(src.ok()) << src.error().message();
    const FrameFormat& f = (*src)->format();
    EXPECT_EQ(f.bytesperline, 32u);  // the driver's stride, not 2 * width
    EXPECT_EQ(f.sizeimage, 128u);
    EXPECT_EQ(f.ycbcr_enc, static_cast<uint32_t>(V4L2_YCBCR_ENC_601));
    EXPECT_EQ((*src)->buffer_count(), 3u);
    EXPECT_EQ(dev.streamons, 1);
    auto dec = FrameDecoder::create(f);
    ASSERT_TRUE(dec.ok());
    for (int n = 0; n < 5; ++n) {
      auto raw = (*src)->next_frame();
      ASSERT_TRUE(raw.ok()) << raw.error().message();
      ASSERT_EQ(raw->size(), 128u);
      auto img = dec->decode(raw->data(), raw->size(), "frame");
      ASSERT_TRUE(img.ok());
      const float want = (FakeV4l2Device::luma_of_frame(n) - 16.0f) / 219.0f;
      for (int x = 0; x < 8; ++x) EXPECT_NEAR(img->at(x, 3, 0), want, 1e-6) << "frame " << n << " x " << x;
    }
    EXPECT_EQ(dev.eintr_seen, 2);   // select() interrupted twice, retried
    EXPECT_EQ(dev.eagain_seen, 3);  // DQBUF said "try again" three times, retried
    EXPECT_EQ((*src)->describe()["card"], "Fake Camera");
  }
  EXPECT_EQ(dev.streamoffs, 1);
  EXPECT_EQ(dev.closes, 1);
}

TEST(V4l2Source, ControlsAreSwitchedToManualAndReadBack) {
  FakeV4l2Device dev;
  auto src = V4l2Source::open(options(), dev);
  ASSERT_TRUE(src.ok());
  ControlRequest req;
  req.exposure_us = 1234;  // 12 steps of 100 us, which the fake rounds to 10
  req.gain = 7;
  auto applied = (*src)->apply_controls(req);
  ASSERT_TRUE(applied.ok()) << applied.error().message();
  EXPECT_EQ(dev.controls[V4L2_CID_EXPOSURE_AUTO], V4L2_EXPOSURE_MANUAL);
  ASSERT_TRUE(applied->exposure_seconds.has_value());
  EXPECT_NEAR(*applied->exposure_seconds, 10 * 100e-6, 1e-12);  // what the driver holds, not what was asked
  bool saw_exposure = false;
  for (const AppliedControl& c : applied->controls)
    if (c.name == "exposure_time_absolute") {
      saw_exposure = true;
      EXPECT_EQ(*c.requested, 12);
      EXPECT_EQ(c.applied, 10);
    }
  EXPECT_TRUE(saw_exposure);
  EXPECT_EQ(applied->warnings.size(), 1u);
  EXPECT_EQ(dev.controls[V4L2_CID_GAIN], 7);

  ControlRequest too_long;
  too_long.exposure_us = 10'000'000;  // 100000 steps, above the range 1..5000
  auto refused = (*src)->apply_controls(too_long);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message().find("outside the driver's range 1..5000"), std::string::npos);
}

TEST(V4l2Source, MissingGainControlIsAnError) {
  FakeV4l2Device dev;
  dev.has_gain = false;
  auto src = V4l2Source::open(options(), dev);
  ASSERT_TRUE(src.ok());
  ControlRequest req;
  req.gain = 3;
  auto applied = (*src)->apply_controls(req);
  ASSERT_FALSE(applied.ok());
  EXPECT_EQ(applied.error().code(), wtex::ErrorCode::Unsupported);
}

TEST(V4l2Source, FramesAfterAControlChangeAreDiscarded) {
  FakeV4l2Device dev;
  auto src = V4l2Source::open(options(), dev);
  ASSERT_TRUE(src.ok());
  ASSERT_TRUE((*src)->apply_controls(ControlRequest{}).ok());
  auto dec = FrameDecoder::create((*src)->format());
  ASSERT_TRUE(dec.ok());
  const ResponseCurve lin = ResponseCurve::srgb();
  auto avg = average_frames(**src, *dec, lin, 4, 2, "shot");
  ASSERT_TRUE(avg.ok()) << avg.error().message();
  // Frames 0..3 dropped; frames 4 and 5 averaged in linear light.
  const double a = lin.to_linear(0, (FakeV4l2Device::luma_of_frame(4) - 16.0f) / 219.0f);
  const double b = lin.to_linear(0, (FakeV4l2Device::luma_of_frame(5) - 16.0f) / 219.0f);
  EXPECT_NEAR(avg->image.at(2, 1, 0), (a + b) / 2, 1e-6);
  EXPECT_EQ(dev.frames, 6);
}

TEST(V4l2Source, BusyDeviceSaysSo) {
  for (int where = 0; where < 3; ++where) {
    FakeV4l2Device dev;
    dev.busy_on_open = where == 0;
    dev.busy_on_s_fmt = where == 1;
    dev.busy_on_reqbufs = where == 2;
    auto src = V4l2Source::open(options(), dev);
    ASSERT_FALSE(src.ok()) << where;
    EXPECT_NE(src.error().message().find("/dev/fake-video0: the device is busy"), std::string::npos)
        << src.error().message();
    EXPECT_EQ(dev.opens, dev.closes) << "the node is closed again after the error";
  }
}

TEST(V4l2Source, UnofferedFormatListsWhatIsOffered) {
  FakeV4l2Device dev;
  dev.formats = {V4L2_PIX_FMT_MJPEG};
  auto src = V4l2Source::open(options(V4L2_PIX_FMT_YUYV), dev);
  ASSERT_FALSE(src.ok());
  EXPECT_EQ(src.error().code(), wtex::ErrorCode::Unsupported);
  EXPECT_NE(src.error().message().find("does not offer pixel format 'YUYV'"), std::string::npos);
  EXPECT_NE(src.error().message().find("'MJPG' (Motion-JPEG)"), std::string::npos) << src.error().message();
}

TEST(V4l2Source, WrongSizeNamesTheOfferedSizes) {
  FakeV4l2Device dev;
  V4l2Options o = options();
  o.width = 640;
  o.height = 480;
  auto src = V4l2Source::open(o, dev);
  ASSERT_FALSE(src.ok());
  EXPECT_NE(src.error().message().find("the driver gives 8x4"), std::string::npos) << src.error().message();
}

TEST(V4l2Source, MetadataNodeIsNotACaptureDevice) {
  FakeV4l2Device dev;
  dev.caps = V4L2_CAP_META_CAPTURE | V4L2_CAP_STREAMING;
  auto src = V4l2Source::open(options(), dev);
  ASSERT_FALSE(src.ok());
  EXPECT_EQ(src.error().code(), wtex::ErrorCode::InvalidArgument);
  EXPECT_NE(src.error().message().find("metadata-capture"), std::string::npos) << src.error().message();
}

TEST(V4l2Source, MissingNodeIsNotFound) {
  FakeV4l2Device dev;
  V4l2Options o = options();
  o.device = "/dev/video-does-not-exist";
  auto src = V4l2Source::open(o, dev);
  ASSERT_FALSE(src.ok());
  EXPECT_EQ(src.error().code(), wtex::ErrorCode::NotFound);
  EXPECT_NE(src.error().message().find("/dev/video-does-not-exist: no such video device"), std::string::npos);
}

TEST(V4l2List, ListsFormatsSizesAndIntervals) {
  FakeV4l2Device dev;
  char* buf = nullptr;
  size_t len = 0;
  std::FILE* out = open_memstream(&buf, &len);
  ASSERT_TRUE(list_devices(out, "/dev/fake-video0", dev).ok());
  std::fclose(out);
  const std::string text(buf, len);
  std::free(buf);
  EXPECT_NE(text.find("Fake Camera"), std::string::npos) << text;
  EXPECT_NE(text.find("[0]: 'YUYV' (YUYV 4:2:2)"), std::string::npos) << text;
  EXPECT_NE(text.find("[1]: 'MJPG' (Motion-JPEG, compressed)"), std::string::npos) << text;
  EXPECT_NE(text.find("Size: Discrete 8x4"), std::string::npos) << text;
  EXPECT_NE(text.find("Interval: Discrete 0.033s (30.000 fps)"), std::string::npos) << text;
}
