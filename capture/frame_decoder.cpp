// YUYV and MJPG frames -> R'G'B' through one Y'CbCr conversion.
#include "capture/frame_decoder.h"

#include <linux/videodev2.h>

namespace wtex::capture {

Result<FrameDecoder> FrameDecoder::create(const FrameFormat& format) {
  WTEX_TRY(check_frame_format(format, "frame format"));
  auto e = resolve_ycbcr_encoding(format);
  if (!e) return e.error();
  return FrameDecoder(format, *e);
}

Result<ImageF> FrameDecoder::decode(const uint8_t* data, size_t bytes, const std::string& what) {
  if (format_.fourcc == V4L2_PIX_FMT_YUYV) return decode_yuyv(data, bytes, what);
  return decode_mjpeg(data, bytes, what);
}

Result<ImageF> FrameDecoder::decode_yuyv(const uint8_t* data, size_t bytes, const std::string& what) const {
  const int w = format_.width, h = format_.height;
  const size_t row_bytes = (static_cast<size_t>(w) + 1) / 2 * 4;
  const size_t stride = format_.bytesperline;  // >= row_bytes (check_frame_format)
  const size_t needed = stride * static_cast<size_t>(h - 1) + row_bytes;
  if (bytes < needed)
    return make_error(ErrorCode::Truncated, what + ": YUYV frame has " + std::to_string(bytes) + " bytes, " +
                                                std::to_string(h) + " rows of stride " + std::to_string(stride) +
                                                " need " + std::to_string(needed));
  ImageF out(w, h, 3);
  for (int y = 0; y < h; ++y) {
    const uint8_t* row = data + static_cast<size_t>(y) * stride;
    float* dst = out.data.data() + out.index(0, y, 0);
    for (int x = 0; x < w; ++x) {
      // Byte order Y0 Cb Y1 Cr: the pair (2k, 2k+1) shares Cb and Cr.
      const uint8_t* pair = row + static_cast<size_t>(x / 2) * 4;
      to_rgb_.convert(pair[(x & 1) ? 2 : 0], pair[1], pair[3], dst + static_cast<size_t>(x) * 3);
    }
  }
  return out;
}

Result<ImageF> FrameDecoder::decode_mjpeg(const uint8_t* data, size_t bytes, const std::string& what) {
  if (!mjpeg_) mjpeg_ = std::make_shared<MjpegPlaneDecoder>();
  auto planes = mjpeg_->decode(data, bytes, what);
  if (!planes) return planes.error();
  const YcbcrPlanes& p = *planes;
  if (p.width != format_.width || p.height != format_.height)
    return make_error(ErrorCode::InvalidData, what + ": JPEG is " + std::to_string(p.width) + "x" +
                                                  std::to_string(p.height) + " but the stream format is " +
                                                  std::to_string(format_.width) + "x" + std::to_string(format_.height));
  ImageF out(p.width, p.height, 3);
  // h_sub and v_sub are 1, 2 or 4 (tjMCUWidth/Height / 8), never 0.
  for (int y = 0; y < p.height; ++y) {
    const uint8_t* yrow = p.y.data() + static_cast<size_t>(y) * static_cast<size_t>(p.y_stride);
    const size_t crow = static_cast<size_t>(y / p.v_sub) * static_cast<size_t>(p.c_stride);
    float* dst = out.data.data() + out.index(0, y, 0);
    for (int x = 0; x < p.width; ++x) {
      uint8_t cb = 128, cr = 128;
      if (!p.gray) {
        const size_t c = crow + static_cast<size_t>(x / p.h_sub);
        cb = p.cb[c];
        cr = p.cr[c];
      }
      to_rgb_.convert(yrow[x], cb, cr, dst + static_cast<size_t>(x) * 3);
    }
  }
  return out;
}

}  // namespace wtex::capture
