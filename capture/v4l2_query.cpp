// V4L2 enumeration ioctls (see v4l2_query.h).
#include "capture/v4l2_query.h"

#include <linux/videodev2.h>

#include <cerrno>
#include <cstring>

namespace wtex::capture {

int xioctl(V4l2Syscalls& sys, int fd, unsigned long request, void* arg) {
  int r;
  do {
    r = sys.ioctl(fd, request, arg);
  } while (r == -1 && errno == EINTR);
  return r;
}

std::string errno_message(const std::string& what, const char* call, int err) {
  return what + ": " + call + " failed: " + std::strerror(err) + " (errno " + std::to_string(err) + ")";
}

namespace {

std::string fixed_string(const uint8_t* s, size_t n) {
  size_t len = 0;
  while (len < n && s[len] != 0) ++len;
  return std::string(reinterpret_cast<const char*>(s), len);
}

}  // namespace

Result<DeviceIdentity> query_identity(V4l2Syscalls& sys, int fd, const std::string& path) {
  v4l2_capability cap{};
  if (xioctl(sys, fd, VIDIOC_QUERYCAP, &cap) < 0) {
    const int err = errno;
    if (err == ENOTTY || err == EINVAL)
      return make_error(ErrorCode::InvalidArgument,
                        path + ": not a V4L2 device (VIDIOC_QUERYCAP: " + std::strerror(err) +
                            "); pass a camera node such as /dev/video0 (wtex-capture --list shows them)");
    return make_error(ErrorCode::Io, errno_message(path, "VIDIOC_QUERYCAP", err));
  }
  DeviceIdentity id;
  id.driver = fixed_string(cap.driver, sizeof cap.driver);
  id.card = fixed_string(cap.card, sizeof cap.card);
  id.bus_info = fixed_string(cap.bus_info, sizeof cap.bus_info);
  id.version = cap.version;
  id.capabilities = (cap.capabilities & V4L2_CAP_DEVICE_CAPS) ? cap.device_caps : cap.capabilities;
  return id;
}

bool is_streaming_capture(const DeviceIdentity& id) {
  return (id.capabilities & V4L2_CAP_VIDEO_CAPTURE) && (id.capabilities & V4L2_CAP_STREAMING);
}

std::string capability_names(uint32_t caps) {
  static const std::pair<uint32_t, const char*> names[] = {
      {V4L2_CAP_VIDEO_CAPTURE, "video-capture"},     {V4L2_CAP_VIDEO_CAPTURE_MPLANE, "video-capture-mplane"},
      {V4L2_CAP_VIDEO_OUTPUT, "video-output"},       {V4L2_CAP_VIDEO_M2M, "m2m"},
      {V4L2_CAP_META_CAPTURE, "metadata-capture"},   {V4L2_CAP_READWRITE, "read-write"},
      {V4L2_CAP_STREAMING, "streaming"},             {V4L2_CAP_EXT_PIX_FORMAT, "ext-pix-format"}};
  std::string s;
  for (const auto& [bit, name] : names)
    if (caps & bit) {
      // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive)
      // on a conditional "" / " " + std::string here.
      if (!s.empty()) s += ' ';
      s += name;
    }
  return s.empty() ? "none" : s;
}

std::vector<FormatDescription> enumerate_formats(V4l2Syscalls& sys, int fd, bool with_sizes) {
  std::vector<FormatDescription> out;
  // Indices run until the driver answers EINVAL; a cap keeps a broken driver
  // from looping forever.
  for (uint32_t i = 0; i < 256; ++i) {
    v4l2_fmtdesc d{};
    d.index = i;
    d.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (xioctl(sys, fd, VIDIOC_ENUM_FMT, &d) < 0) break;
    FormatDescription f;
    f.fourcc = d.pixelformat;
    f.description = fixed_string(d.description, sizeof d.description);
    f.compressed = d.flags & V4L2_FMT_FLAG_COMPRESSED;
    f.emulated = d.flags & V4L2_FMT_FLAG_EMULATED;
    if (with_sizes) {
      for (uint32_t k = 0; k < 1024; ++k) {
        v4l2_frmsizeenum s{};
        s.index = k;
        s.pixel_format = f.fourcc;
        if (xioctl(sys, fd, VIDIOC_ENUM_FRAMESIZES, &s) < 0) break;
        FrameSize size;
        if (s.type == V4L2_FRMSIZE_TYPE_DISCRETE) {
          size.width = s.discrete.width;
          size.height = s.discrete.height;
          for (uint32_t n = 0; n < 256; ++n) {
            v4l2_frmivalenum iv{};
            iv.index = n;
            iv.pixel_format = f.fourcc;
            iv.width = size.width;
            iv.height = size.height;
            if (xioctl(sys, fd, VIDIOC_ENUM_FRAMEINTERVALS, &iv) < 0) break;
            FrameInterval fi;
            if (iv.type == V4L2_FRMIVAL_TYPE_DISCRETE) {
              fi.num = iv.discrete.numerator;
              fi.den = iv.discrete.denominator;
              size.intervals.push_back(fi);
            } else {
              fi.discrete = false;
              fi.min_num = iv.stepwise.min.numerator;
              fi.min_den = iv.stepwise.min.denominator;
              fi.max_num = iv.stepwise.max.numerator;
              fi.max_den = iv.stepwise.max.denominator;
              fi.step_num = iv.stepwise.step.numerator;
              fi.step_den = iv.stepwise.step.denominator;
              size.intervals.push_back(fi);
              break;  // stepwise/continuous: one entry describes all
            }
          }
          f.sizes.push_back(size);
        } else {
          size.discrete = false;
          size.min_w = s.stepwise.min_width;
          size.max_w = s.stepwise.max_width;
          size.step_w = s.stepwise.step_width;
          size.min_h = s.stepwise.min_height;
          size.max_h = s.stepwise.max_height;
          size.step_h = s.stepwise.step_height;
          f.sizes.push_back(size);
          break;
        }
      }
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace wtex::capture
