// libjpeg-turbo (TurboJPEG API) decoding of one JPEG frame to its Y'CbCr
// planes, without libjpeg's own colour conversion, so MJPG frames share the
// Y'CbCr -> R'G'B' step (and its matrix/range choice) with YUYV.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/core/result.h"

namespace wtex::capture {

struct YcbcrPlanes {
  int width = 0, height = 0;
  // Chroma subsampling factors: chroma sample (x / h_sub, y / v_sub) covers
  // pixel (x, y). 1 for 4:4:4, h_sub = 2 for 4:2:2, both 2 for 4:2:0.
  int h_sub = 1, v_sub = 1;
  bool gray = false;  // a greyscale JPEG: Cb = Cr = 128
  std::vector<uint8_t> y, cb, cr;
  int y_stride = 0, c_stride = 0;
};

class MjpegPlaneDecoder {
 public:
  MjpegPlaneDecoder();
  ~MjpegPlaneDecoder();
  MjpegPlaneDecoder(const MjpegPlaneDecoder&) = delete;
  MjpegPlaneDecoder& operator=(const MjpegPlaneDecoder&) = delete;

  // InvalidData naming `what` for undecodable data, warnings included;
  // Unsupported for CMYK/YCCK/RGB JPEGs.
  Result<YcbcrPlanes> decode(const uint8_t* data, size_t bytes, const std::string& what);

 private:
  void* handle_ = nullptr;  // tjhandle
};

}  // namespace wtex::capture
