// FrameSource on a V4L2 capture node with raw ioctls (no libv4l: its format
// emulation would convert pixels before we see them). Single-planar video
// capture, mmap streaming: REQBUFS, QUERYBUF + mmap, QBUF, STREAMON, then
// select() with a timeout and DQBUF/QBUF per frame, retrying EINTR and
// EAGAIN. The driver's bytesperline and sizeimage are used as returned.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "capture/frame_source.h"
#include "capture/v4l2_query.h"
#include "capture/v4l2_syscalls.h"

namespace wtex::capture {

struct V4l2Options {
  std::string device = "/dev/video0";
  uint32_t fourcc = 0;       // V4L2_PIX_FMT_YUYV or V4L2_PIX_FMT_MJPEG
  int width = 0, height = 0;  // must be what the driver gives
  double fps = 0;            // 0: leave the driver's frame interval
  int buffers = 4;           // requested mmap buffers (the driver may give more)
  int timeout_ms = 3000;     // select() timeout per frame
};

class V4l2Source final : public FrameSource {
 public:
  // Opens and configures the device and starts streaming. Errors name the
  // device: NotFound (no such node; the message lists the /dev/video* that
  // exist, or says there are none), InvalidArgument (not a V4L2 capture
  // node, size the driver will not give), Unsupported (pixel format not
  // offered: the message lists what is), Io "... is busy" for EBUSY.
  static Result<std::unique_ptr<V4l2Source>> open(const V4l2Options& options,
                                                  V4l2Syscalls& sys = real_v4l2_syscalls());
  ~V4l2Source() override;

  const FrameFormat& format() const override { return format_; }
  nlohmann::json describe() const override;
  Result<AppliedControls> apply_controls(const ControlRequest& request) override;
  Result<std::vector<uint8_t>> next_frame() override;

  size_t buffer_count() const { return buffers_.size(); }

 private:
  struct Buffer {
    void* start = nullptr;
    size_t length = 0;
  };
  V4l2Source(V4l2Syscalls& sys, std::string path) : sys_(sys), path_(std::move(path)) {}
  Status configure(const V4l2Options& options);
  Status start_streaming(int count);
  void stop();

  V4l2Syscalls& sys_;
  std::string path_;
  int fd_ = -1;
  DeviceIdentity identity_;
  FrameFormat format_;
  double fps_ = 0;
  int timeout_ms_ = 3000;
  std::vector<Buffer> buffers_;
  bool streaming_ = false;
};

// Existing /dev/video* nodes, sorted ("/dev/video0", "/dev/video1", ...).
std::vector<std::string> list_video_nodes();

}  // namespace wtex::capture
