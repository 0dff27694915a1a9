// Opening, configuring and streaming a V4L2 capture node (see v4l2_source.h).
// The radiometric controls are in v4l2_controls.cpp.
#include "capture/v4l2_source.h"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "capture/interrupt.h"

namespace wtex::capture {

namespace fs = std::filesystem;

std::vector<std::string> list_video_nodes() {
  std::vector<std::string> nodes;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/dev", ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("video", 0) == 0 && name.size() > 5 &&
        std::all_of(name.begin() + 5, name.end(), [](char c) { return c >= '0' && c <= '9'; }))
      nodes.push_back(e.path().string());
  }
  // Numeric order: video2 before video10.
  std::sort(nodes.begin(), nodes.end(), [](const std::string& a, const std::string& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  return nodes;
}

namespace {

Error busy_error(const std::string& path, const char* call) {
  return make_error(ErrorCode::Io, path + ": the device is busy (" + call +
                                       ": EBUSY): another program is streaming from it (a browser, a video call, "
                                       "cheese, another wtex-capture); close it and run again");
}

std::string offered_formats(V4l2Syscalls& sys, int fd) {
  std::string s;
  for (const FormatDescription& f : enumerate_formats(sys, fd, false))
    s += (s.empty() ? "'" : ", '") + fourcc_string(f.fourcc) + "' (" + f.description + ")";
  return s.empty() ? "none" : s;
}

std::string offered_sizes(V4l2Syscalls& sys, int fd, uint32_t fourcc) {
  std::string s;
  for (const FormatDescription& f : enumerate_formats(sys, fd, true)) {
    if (f.fourcc != fourcc) continue;
    for (const FrameSize& z : f.sizes)
      s += (s.empty() ? "" : ", ") + (z.discrete ? std::to_string(z.width) + "x" + std::to_string(z.height)
                                                 : std::to_string(z.min_w) + "x" + std::to_string(z.min_h) + ".." +
                                                       std::to_string(z.max_w) + "x" + std::to_string(z.max_h));
  }
  return s.empty() ? "unknown" : s;
}

}  // namespace

Result<std::unique_ptr<V4l2Source>> V4l2Source::open(const V4l2Options& options, V4l2Syscalls& sys) {
  std::unique_ptr<V4l2Source> src(new V4l2Source(sys, options.device));
  // Non-blocking: DQBUF never blocks; select() does the waiting, with a timeout.
  src->fd_ = sys.open(options.device.c_str(), O_RDWR | O_NONBLOCK);
  if (src->fd_ < 0) {
    const int err = errno;
    if (err == ENOENT || err == ENODEV || err == ENXIO) {
      const std::vector<std::string> nodes = list_video_nodes();
      std::string have;
      for (const std::string& n : nodes) have += (have.empty() ? "" : ", ") + n;
      return make_error(ErrorCode::NotFound,
                        options.device + ": no such video device (" +
                            (nodes.empty() ? std::string("no /dev/video* exists on this machine: is a camera plugged "
                                                         "in and its driver loaded?")
                                           : "present: " + have) +
                            ")");
    }
    if (err == EBUSY) return busy_error(options.device, "open");
    if (err == EACCES || err == EPERM)
      return make_error(ErrorCode::Io, options.device + ": permission denied (add your user to the 'video' group)");
    return make_error(ErrorCode::Io, errno_message(options.device, "open", err));
  }
  WTEX_TRY(src->configure(options));
  return src;
}

Status V4l2Source::configure(const V4l2Options& o) {
  auto id = query_identity(sys_, fd_, path_);
  if (!id) return id.error();
  identity_ = *id;
  if (!is_streaming_capture(identity_))
    return make_error(ErrorCode::InvalidArgument,
                      path_ + ": '" + identity_.card + "' (" + identity_.driver +
                          ") is not a single-planar video capture node with streaming I/O (it offers: " +
                          capability_names(identity_.capabilities) +
                          "); UVC cameras also create metadata nodes, try the other /dev/video* of the camera");
  timeout_ms_ = o.timeout_ms;

  bool offered = false;
  for (const FormatDescription& f : enumerate_formats(sys_, fd_, false)) offered = offered || f.fourcc == o.fourcc;
  if (!offered)
    return make_error(ErrorCode::Unsupported, path_ + ": the camera does not offer pixel format '" +
                                                  fourcc_string(o.fourcc) + "'; it offers " +
                                                  offered_formats(sys_, fd_) +
                                                  " (wtex-capture converts only YUYV and MJPG)");

  v4l2_format fmt{};
  fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  fmt.fmt.pix.width = static_cast<uint32_t>(o.width);
  fmt.fmt.pix.height = static_cast<uint32_t>(o.height);
  fmt.fmt.pix.pixelformat = o.fourcc;
  fmt.fmt.pix.field = V4L2_FIELD_NONE;
  if (xioctl(sys_, fd_, VIDIOC_S_FMT, &fmt) < 0) {
    const int err = errno;
    if (err == EBUSY) return busy_error(path_, "VIDIOC_S_FMT");
    return make_error(ErrorCode::Io, errno_message(path_, "VIDIOC_S_FMT", err));
  }
  if (fmt.fmt.pix.pixelformat != o.fourcc)
    return make_error(ErrorCode::Unsupported, path_ + ": asked for '" + fourcc_string(o.fourcc) +
                                                  "', the driver chose '" + fourcc_string(fmt.fmt.pix.pixelformat) +
                                                  "'; it offers " + offered_formats(sys_, fd_));
  if (fmt.fmt.pix.width != static_cast<uint32_t>(o.width) || fmt.fmt.pix.height != static_cast<uint32_t>(o.height))
    return make_error(ErrorCode::InvalidArgument,
                      path_ + ": asked for " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                          ", the driver gives " + std::to_string(fmt.fmt.pix.width) + "x" +
                          std::to_string(fmt.fmt.pix.height) + " for '" + fourcc_string(o.fourcc) +
                          "' (sizes offered: " + offered_sizes(sys_, fd_, o.fourcc) +
                          "); the calibration must be made at the capture size");
  if (fmt.fmt.pix.field != V4L2_FIELD_NONE && fmt.fmt.pix.field != V4L2_FIELD_ANY)
    return make_error(ErrorCode::Unsupported, path_ + ": interlaced video (field " +
                                                  std::to_string(fmt.fmt.pix.field) + ") is not supported");
  format_.fourcc = fmt.fmt.pix.pixelformat;
  format_.width = static_cast<int>(fmt.fmt.pix.width);
  format_.height = static_cast<int>(fmt.fmt.pix.height);
  format_.bytesperline = fmt.fmt.pix.bytesperline;
  format_.sizeimage = fmt.fmt.pix.sizeimage;
  format_.colorspace = fmt.fmt.pix.colorspace;
  // ycbcr_enc, quantization and xfer_func are only defined with the extended
  // pixel format (priv == V4L2_PIX_FMT_PRIV_MAGIC); otherwise they read as 0 = DEFAULT.
  if (fmt.fmt.pix.priv == V4L2_PIX_FMT_PRIV_MAGIC) {
    format_.ycbcr_enc = fmt.fmt.pix.ycbcr_enc;
    format_.quantization = fmt.fmt.pix.quantization;
    format_.xfer_func = fmt.fmt.pix.xfer_func;
  }
  WTEX_TRY(check_frame_format(format_, path_));

  if (o.fps > 0) {
    v4l2_streamparm parm{};
    parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (xioctl(sys_, fd_, VIDIOC_G_PARM, &parm) < 0 || !(parm.parm.capture.capability & V4L2_CAP_TIMEPERFRAME))
      return make_error(ErrorCode::Unsupported, path_ + ": the driver cannot set the frame rate (--fps)");
    parm.parm.capture.timeperframe.numerator = 1000;
    parm.parm.capture.timeperframe.denominator = static_cast<uint32_t>(std::lround(o.fps * 1000.0));
    if (xioctl(sys_, fd_, VIDIOC_S_PARM, &parm) < 0)
      return make_error(ErrorCode::Io, errno_message(path_, "VIDIOC_S_PARM", errno));
    const auto& tpf = parm.parm.capture.timeperframe;
    fps_ = tpf.numerator > 0 ? static_cast<double>(tpf.denominator) / tpf.numerator : 0;  // guard: numerator 0 = unknown
  }
  return start_streaming(o.buffers);
}

Status V4l2Source::start_streaming(int count) {
  v4l2_requestbuffers req{};
  req.count = static_cast<uint32_t>(std::max(count, 2));
  req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  req.memory = V4L2_MEMORY_MMAP;
  if (xioctl(sys_, fd_, VIDIOC_REQBUFS, &req) < 0) {
    const int err = errno;
    if (err == EBUSY) return busy_error(path_, "VIDIOC_REQBUFS");
    if (err == EINVAL) return make_error(ErrorCode::Unsupported, path_ + ": the driver does not support mmap streaming");
    return make_error(ErrorCode::Io, errno_message(path_, "VIDIOC_REQBUFS", err));
  }
  if (req.count < 2 || req.count > 64)
    return make_error(ErrorCode::Io, path_ + ": the driver granted " + std::to_string(req.count) + " buffers (need 2..64)");
  for (uint32_t i = 0; i < req.count; ++i) {
    v4l2_buffer b{};
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    b.index = i;
    if (xioctl(sys_, fd_, VIDIOC_QUERYBUF, &b) < 0)
      return make_error(ErrorCode::Io, errno_message(path_, "VIDIOC_QUERYBUF", errno));
    if (b.length < format_.sizeimage)
      return make_error(ErrorCode::Io, path_ + ": buffer " + std::to_string(i) + " holds " + std::to_string(b.length) +
                                           " bytes, below sizeimage " + std::to_string(format_.sizeimage));
    void* p = sys_.map(b.length, fd_, static_cast<off_t>(b.m.offset));
    if (p == MAP_FAILED) return make_error(ErrorCode::Io, errno_message(path_, "mmap", errno));
    buffers_.push_back({p, b.length});
  }
  for (uint32_t i = 0; i < buffers_.size(); ++i) {
    v4l2_buffer b{};
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    b.index = i;
    if (xioctl(sys_, fd_, VIDIOC_QBUF, &b) < 0) return make_error(ErrorCode::Io, errno_message(path_, "VIDIOC_QBUF", errno));
  }
  v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (xioctl(sys_, fd_, VIDIOC_STREAMON, &type) < 0) {
    const int err = errno;
    if (err == EBUSY) return busy_error(path_, "VIDIOC_STREAMON");
    // ENOSPC: the USB bus has no bandwidth left for this format and rate.
    if (err == ENOSPC)
      return make_error(ErrorCode::Io, path_ + ": VIDIOC_STREAMON: no USB bandwidth left for this format (ENOSPC); "
                                               "use MJPG, a lower size or frame rate, or another USB port");
    return make_error(ErrorCode::Io, errno_message(path_, "VIDIOC_STREAMON", err));
  }
  streaming_ = true;
  return ok_status();
}

Result<std::vector<uint8_t>> V4l2Source::next_frame() {
  // Each spurious wake-up (EAGAIN after select) or signal (EINTR) loops; a
  // bound keeps a misbehaving driver from spinning forever.
  for (int attempt = 0; attempt < 1000; ++attempt) {
    if (interrupted()) return make_error(ErrorCode::Io, path_ + ": interrupted");
    const int ready = sys_.wait_readable(fd_, timeout_ms_);
    if (ready < 0) {
      if (errno == EINTR) continue;
      return make_error(ErrorCode::Io, errno_message(path_, "select", errno));
    }
    if (ready == 0)
      return make_error(ErrorCode::Io, path_ + ": no frame within " + std::to_string(timeout_ms_) +
                                           " ms (camera unplugged, or exposure longer than the timeout?)");
    v4l2_buffer b{};
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    if (sys_.ioctl(fd_, VIDIOC_DQBUF, &b) < 0) {
      if (errno == EAGAIN || errno == EINTR) continue;
      return make_error(ErrorCode::Io, errno_message(path_, "VIDIOC_DQBUF", errno));
    }
    if (b.index >= buffers_.size())
      return make_error(ErrorCode::Io, path_ + ": driver returned buffer index " + std::to_string(b.index));
    const Buffer& buf = buffers_[b.index];
    const bool damaged = (b.flags & V4L2_BUF_FLAG_ERROR) || b.bytesused == 0 || b.bytesused > buf.length;
    std::vector<uint8_t> bytes;
    if (!damaged) {
      const uint8_t* p = static_cast<const uint8_t*>(buf.start);
      bytes.assign(p, p + b.bytesused);
    }
    const uint32_t used = b.bytesused;
    if (xioctl(sys_, fd_, VIDIOC_QBUF, &b) < 0) return make_error(ErrorCode::Io, errno_message(path_, "VIDIOC_QBUF", errno));
    if (damaged)
      return make_error(ErrorCode::InvalidData, path_ + ": the driver flagged frame " + std::to_string(b.sequence) +
                                                    " as damaged (bytesused " + std::to_string(used) + ")");
    return bytes;
  }
  return make_error(ErrorCode::Io, path_ + ": no frame after 1000 retries (EAGAIN/EINTR)");
}

nlohmann::json V4l2Source::describe() const {
  nlohmann::json j = {{"kind", "v4l2"},
                      {"path", path_},
                      {"driver", identity_.driver},
                      {"card", identity_.card},
                      {"bus_info", identity_.bus_info},
                      {"driver_version", std::to_string(identity_.version >> 16) + "." +
                                             std::to_string((identity_.version >> 8) & 0xff) + "." +
                                             std::to_string(identity_.version & 0xff)},
                      {"buffers", buffers_.size()}};
  if (fps_ > 0) j["fps"] = fps_;
  return j;
}

void V4l2Source::stop() {
  if (fd_ < 0) return;
  if (streaming_) {
    v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    xioctl(sys_, fd_, VIDIOC_STREAMOFF, &type);
    streaming_ = false;
  }
  for (const Buffer& b : buffers_) sys_.unmap(b.start, b.length);
  if (!buffers_.empty()) {
    v4l2_requestbuffers req{};
    req.count = 0;
    req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    req.memory = V4L2_MEMORY_MMAP;
    xioctl(sys_, fd_, VIDIOC_REQBUFS, &req);
  }
  buffers_.clear();
  sys_.close(fd_);
  fd_ = -1;
}

V4l2Source::~V4l2Source() { stop(); }

}  // namespace wtex::capture
