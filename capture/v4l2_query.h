// Read-only V4L2 queries shared by the device source and --list: ioctl with
// EINTR retry, capabilities, formats, frame sizes and frame intervals.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "capture/v4l2_syscalls.h"
#include "common/core/result.h"

namespace wtex::capture {

// ioctl, retried while it fails with EINTR.
int xioctl(V4l2Syscalls& sys, int fd, unsigned long request, void* arg);
// "<what>: <call> failed: <strerror> (errno N)".
std::string errno_message(const std::string& what, const char* call, int err);

struct DeviceIdentity {
  std::string driver, card, bus_info;
  uint32_t version = 0;
  uint32_t capabilities = 0;  // device_caps when the driver reports them, else capabilities
};

// VIDIOC_QUERYCAP; a file that answers ENOTTY/EINVAL is "not a V4L2 device".
Result<DeviceIdentity> query_identity(V4l2Syscalls& sys, int fd, const std::string& path);
// Single-planar video capture with streaming I/O?
bool is_streaming_capture(const DeviceIdentity& id);
std::string capability_names(uint32_t caps);  // "video-capture streaming metadata-capture ..."

struct FrameInterval {
  bool discrete = true;
  uint32_t num = 0, den = 0;                 // discrete: seconds = num / den
  uint32_t min_num = 0, min_den = 0, max_num = 0, max_den = 0, step_num = 0, step_den = 0;
};
struct FrameSize {
  bool discrete = true;
  uint32_t width = 0, height = 0;  // discrete
  uint32_t min_w = 0, max_w = 0, step_w = 0, min_h = 0, max_h = 0, step_h = 0;
  std::vector<FrameInterval> intervals;  // discrete sizes only
};
struct FormatDescription {
  uint32_t fourcc = 0;
  std::string description;
  bool compressed = false, emulated = false;
  std::vector<FrameSize> sizes;
};

// VIDIOC_ENUM_FMT (video capture), and with `with_sizes` ENUM_FRAMESIZES and
// ENUM_FRAMEINTERVALS for each.
std::vector<FormatDescription> enumerate_formats(V4l2Syscalls& sys, int fd, bool with_sizes);

}  // namespace wtex::capture
