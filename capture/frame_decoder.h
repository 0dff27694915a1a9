// Raw frame -> gamma-encoded R'G'B' float image. One decoder per stream: it
// resolves the Y'CbCr encoding once from the FrameFormat and keeps the
// libjpeg-turbo handle for MJPG. The live device and the replay source feed
// the same decoder, so a replayed frame converts exactly like a live one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "capture/frame_format.h"
#include "capture/mjpeg_planes.h"
#include "capture/ycbcr.h"
#include "common/core/result.h"
#include "common/image/image.h"

namespace wtex::capture {

class FrameDecoder {
 public:
  // Checks the format (check_frame_format) and its Y'CbCr encoding.
  static Result<FrameDecoder> create(const FrameFormat& format);

  // Decodes `bytes` bytes (the driver's bytesused) into a 3-channel image of
  // R'G'B' values, nominally [0, 1] and not clamped. YUYV rows are read at
  // the driver's bytesperline; a buffer shorter than the last row's end is
  // Truncated. MJPG must decode to exactly the format's size; libjpeg-turbo
  // warnings (corrupt data) are errors, since a damaged frame must not be
  // averaged in. Chroma is replicated over the pixels that share it
  // (4:2:2 pairs in YUYV, the JPEG's subsampling in MJPG). `what` names the
  // frame in errors.
  Result<ImageF> decode(const uint8_t* data, size_t bytes, const std::string& what);

  const FrameFormat& format() const { return format_; }
  const YcbcrEncoding& encoding() const { return encoding_; }

 private:
  FrameDecoder(const FrameFormat& f, const YcbcrEncoding& e) : format_(f), encoding_(e), to_rgb_(e) {}
  Result<ImageF> decode_yuyv(const uint8_t* data, size_t bytes, const std::string& what) const;
  Result<ImageF> decode_mjpeg(const uint8_t* data, size_t bytes, const std::string& what);

  FrameFormat format_;
  YcbcrEncoding encoding_;
  YcbcrToRgb to_rgb_;
  std::shared_ptr<MjpegPlaneDecoder> mjpeg_;  // created on first MJPG frame
};

}  // namespace wtex::capture
