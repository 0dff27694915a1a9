// A fake V4L2 capture device behind the V4l2Syscalls seam: enough of the
// kernel's behaviour (formats, S_FMT adjusting the request, padded rows,
// mmap buffers, a queue, controls rounded to their step) to run the real
// V4l2Source code on a machine without a camera, plus switches for the
// failures a real device produces (EBUSY, EINTR, EAGAIN, metadata-only
// nodes, formats it does not offer).
#pragma once

#include <linux/videodev2.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "capture/v4l2_syscalls.h"

namespace capture_test {

class FakeV4l2Device : public wtex::capture::V4l2Syscalls {
 public:
  // Behaviour switches.
  std::string path = "/dev/fake-video0";
  std::vector<uint32_t> formats = {V4L2_PIX_FMT_YUYV, V4L2_PIX_FMT_MJPEG};
  uint32_t width = 8, height = 4;     // the only size it offers
  uint32_t stride = 32;               // bytesperline: 16 bytes of pixels + 16 of padding
  uint32_t caps = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING;
  int busy_on_open = 0, busy_on_s_fmt = 0, busy_on_reqbufs = 0;
  int eintr_waits = 0;   // this many select()s fail with EINTR first
  int eagain_dqbufs = 0;  // this many DQBUFs fail with EAGAIN first
  int exposure_step = 5;  // exposure_time_absolute rounds down to a multiple of this
  bool has_gain = true;

  // Observations.
  int opens = 0, closes = 0, streamons = 0, streamoffs = 0, eintr_seen = 0, eagain_seen = 0, frames = 0;
  std::map<uint32_t, int32_t> controls = {{V4L2_CID_EXPOSURE_AUTO, V4L2_EXPOSURE_APERTURE_PRIORITY},
                                          {V4L2_CID_EXPOSURE_ABSOLUTE, 333},
                                          {V4L2_CID_GAIN, 10}};

  // Frame n is flat grey with luma 100 + n (and padding bytes 0xEE).
  static uint8_t luma_of_frame(int n) { return static_cast<uint8_t>(100 + n); }

  int open(const char* p, int) override {
    if (path != p) {
      errno = ENOENT;
      return -1;
    }
    if (busy_on_open) {
      errno = EBUSY;
      return -1;
    }
    ++opens;
    return kFd;
  }
  int close(int) override {
    ++closes;
    return 0;
  }
  void* map(size_t length, int, off_t offset) override {
    const size_t i = static_cast<size_t>(offset) / 4096;
    if (i >= buffers_.size() || length != buffers_[i].size()) {
      errno = EINVAL;
      return MAP_FAILED;
    }
    return buffers_[i].data();
  }
  int unmap(void*, size_t) override { return 0; }
  int wait_readable(int, int) override {
    if (eintr_waits > 0) {
      --eintr_waits;
      ++eintr_seen;
      errno = EINTR;
      return -1;
    }
    return queue_.empty() ? 0 : 1;
  }

  int ioctl(int, unsigned long request, void* arg) override {
    switch (request) {
      case VIDIOC_QUERYCAP: {
        auto* c = static_cast<v4l2_capability*>(arg);
        std::memset(c, 0, sizeof *c);
        std::strcpy(reinterpret_cast<char*>(c->driver), "fakecam");
        std::strcpy(reinterpret_cast<char*>(c->card), "Fake Camera");
        std::strcpy(reinterpret_cast<char*>(c->bus_info), "platform:fake");
        c->capabilities = caps | V4L2_CAP_DEVICE_CAPS;
        c->device_caps = caps;
        return 0;
      }
      case VIDIOC_ENUM_FMT: {
        auto* d = static_cast<v4l2_fmtdesc*>(arg);
        if (d->index >= formats.size()) return fail(EINVAL);
        d->pixelformat = formats[d->index];
        std::strcpy(reinterpret_cast<char*>(d->description), d->pixelformat == V4L2_PIX_FMT_YUYV ? "YUYV 4:2:2" : "Motion-JPEG");
        d->flags = d->pixelformat == V4L2_PIX_FMT_MJPEG ? V4L2_FMT_FLAG_COMPRESSED : 0;
        return 0;
      }
      case VIDIOC_ENUM_FRAMESIZES: {
        auto* s = static_cast<v4l2_frmsizeenum*>(arg);
        if (s->index > 0) return fail(EINVAL);
        s->type = V4L2_FRMSIZE_TYPE_DISCRETE;
        s->discrete.width = width;
        s->discrete.height = height;
        return 0;
      }
      case VIDIOC_ENUM_FRAMEINTERVALS: {
        auto* iv = static_cast<v4l2_frmivalenum*>(arg);
        if (iv->index > 0) return fail(EINVAL);
        iv->type = V4L2_FRMIVAL_TYPE_DISCRETE;
        iv->discrete.numerator = 1;
        iv->discrete.denominator = 30;
        return 0;
      }
      case VIDIOC_S_FMT: {
        if (busy_on_s_fmt) return fail(EBUSY);
        auto* f = static_cast<v4l2_format*>(arg);
        bool offered = false;
        for (uint32_t x : formats) offered = offered || x == f->fmt.pix.pixelformat;
        // Like drivers: an unknown format is replaced, the size snapped.
        if (!offered) f->fmt.pix.pixelformat = formats[0];
        f->fmt.pix.width = width;
        f->fmt.pix.height = height;
        f->fmt.pix.field = V4L2_FIELD_NONE;
        f->fmt.pix.bytesperline = f->fmt.pix.pixelformat == V4L2_PIX_FMT_YUYV ? stride : 0;
        f->fmt.pix.sizeimage = stride * height;
        f->fmt.pix.colorspace = V4L2_COLORSPACE_SRGB;
        f->fmt.pix.priv = V4L2_PIX_FMT_PRIV_MAGIC;
        f->fmt.pix.ycbcr_enc = V4L2_YCBCR_ENC_601;
        f->fmt.pix.quantization = V4L2_QUANTIZATION_LIM_RANGE;
        sizeimage_ = f->fmt.pix.sizeimage;
        return 0;
      }
      case VIDIOC_REQBUFS: {
        if (busy_on_reqbufs) return fail(EBUSY);
        auto* r = static_cast<v4l2_requestbuffers*>(arg);
        buffers_.assign(r->count == 0 ? 0 : 3, std::vector<uint8_t>(sizeimage_));
        r->count = static_cast<uint32_t>(buffers_.size());
        return 0;
      }
      case VIDIOC_QUERYBUF: {
        auto* b = static_cast<v4l2_buffer*>(arg);
        if (b->index >= buffers_.size()) return fail(EINVAL);
        b->length = static_cast<uint32_t>(buffers_[b->index].size());
        b->m.offset = b->index * 4096;
        return 0;
      }
      case VIDIOC_QBUF: {
        auto* b = static_cast<v4l2_buffer*>(arg);
        if (b->index >= buffers_.size()) return fail(EINVAL);
        queue_.push_back(b->index);
        return 0;
      }
      case VIDIOC_DQBUF: {
        if (eagain_dqbufs > 0) {
          --eagain_dqbufs;
          ++eagain_seen;
          return fail(EAGAIN);
        }
        if (queue_.empty()) return fail(EAGAIN);
        auto* b = static_cast<v4l2_buffer*>(arg);
        b->index = queue_.front();
        queue_.pop_front();
        std::vector<uint8_t>& buf = buffers_[b->index];
        std::fill(buf.begin(), buf.end(), 0xEE);
        for (uint32_t y = 0; y < height; ++y)
          for (uint32_t x = 0; x < width; x += 2) {
            uint8_t* p = buf.data() + y * stride + x * 2;
            p[0] = p[2] = luma_of_frame(frames);
            p[1] = p[3] = 128;
          }
        b->bytesused = sizeimage_;
        b->sequence = static_cast<uint32_t>(frames++);
        b->flags = 0;
        return 0;
      }
      case VIDIOC_STREAMON:
        ++streamons;
        return 0;
      case VIDIOC_STREAMOFF:
        ++streamoffs;
        queue_.clear();
        return 0;
      case VIDIOC_QUERYCTRL: {
        auto* q = static_cast<v4l2_queryctrl*>(arg);
        const uint32_t id = q->id;
        std::memset(q, 0, sizeof *q);
        q->id = id;
        if (id == V4L2_CID_EXPOSURE_AUTO) return ctrl(q, "Auto Exposure", 0, 3, 1);
        if (id == V4L2_CID_EXPOSURE_ABSOLUTE) return ctrl(q, "Exposure Time, Absolute", 1, 5000, exposure_step);
        if (id == V4L2_CID_GAIN && has_gain) return ctrl(q, "Gain", 0, 100, 1);
        return fail(EINVAL);
      }
      case VIDIOC_S_CTRL: {
        auto* c = static_cast<v4l2_control*>(arg);
        int32_t v = c->value;
        if (c->id == V4L2_CID_EXPOSURE_ABSOLUTE) v = v / exposure_step * exposure_step;  // latches to the step
        controls[c->id] = v;
        return 0;
      }
      case VIDIOC_G_CTRL: {
        auto* c = static_cast<v4l2_control*>(arg);
        auto it = controls.find(c->id);
        if (it == controls.end()) return fail(EINVAL);
        c->value = it->second;
        return 0;
      }
      default:
        return fail(ENOTTY);
    }
  }

 private:
  static constexpr int kFd = 42;
  static int fail(int e) {
    errno = e;
    return -1;
  }
  static int ctrl(v4l2_queryctrl* q, const char* name, int32_t lo, int32_t hi, int32_t step) {
    std::strcpy(reinterpret_cast<char*>(q->name), name);
    q->minimum = lo;
    q->maximum = hi;
    q->step = step;
    return 0;
  }
  uint32_t sizeimage_ = 0;
  std::vector<std::vector<uint8_t>> buffers_;
  std::deque<uint32_t> queue_;
};

}  // namespace capture_test
