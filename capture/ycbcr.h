// Y'CbCr -> R'G'B' for 8-bit codes, with the matrix (BT.601 or BT.709) and
// the range (limited 16..235/240 or full 0..255) that the driver's
// colour-encoding fields say. Both YUYV and decoded MJPEG planes go through
// this one conversion, so the two paths cannot disagree.
#pragma once

#include <cstdint>
#include <string>

#include "capture/frame_format.h"
#include "common/core/result.h"

namespace wtex::capture {

enum class YcbcrMatrix { Bt601, Bt709 };
enum class YcbcrRange { Limited, Full };

struct YcbcrEncoding {
  YcbcrMatrix matrix = YcbcrMatrix::Bt601;
  YcbcrRange range = YcbcrRange::Limited;
  // How it was decided, for the session record ("driver: ycbcr_enc 601" or
  // "V4L2 default for colorspace srgb").
  std::string reason;
};

// The encoding a frame of `f` uses:
// - matrix: the driver's ycbcr_enc when set (601/xv601/sycc -> BT.601,
//   709/xv709 -> BT.709); when DEFAULT, V4L2's documented default for the
//   colorspace (V4L2_MAP_YCBCR_ENC_DEFAULT: rec709 and dci-p3 -> BT.709,
//   everything else a webcam reports -> BT.601). BT.2020 and SMPTE 240M are
//   Unsupported.
// - range: the driver's quantization when set; when DEFAULT, YUYV follows
//   V4L2_MAP_QUANTIZATION_DEFAULT (limited unless colorspace is jpeg) and
//   MJPG is full range, because a JPEG bitstream is JFIF full-range Y'CbCr
//   whatever colorspace the driver claims for the format.
Result<YcbcrEncoding> resolve_ycbcr_encoding(const FrameFormat& f);

const char* ycbcr_matrix_name(YcbcrMatrix m);  // "bt601" / "bt709"
const char* ycbcr_range_name(YcbcrRange r);    // "limited" / "full"

// Precomputed conversion of one encoding.
class YcbcrToRgb {
 public:
  explicit YcbcrToRgb(const YcbcrEncoding& e);
  // Gamma-encoded R'G'B', nominally [0, 1]. Not clamped: limited-range codes
  // above 235 / 240 and out-of-gamut combinations leave [0, 1], and the
  // linearization step decides what to do with them.
  void convert(uint8_t y, uint8_t cb, uint8_t cr, float* rgb) const {
    const float yy = (static_cast<float>(y) - y_offset_) * y_scale_;
    const float pb = (static_cast<float>(cb) - 128.0f) * c_scale_;
    const float pr = (static_cast<float>(cr) - 128.0f) * c_scale_;
    rgb[0] = yy + r_cr_ * pr;
    rgb[1] = yy - g_cb_ * pb - g_cr_ * pr;
    rgb[2] = yy + b_cb_ * pb;
  }

 private:
  float y_offset_, y_scale_, c_scale_;
  float r_cr_, g_cb_, g_cr_, b_cb_;
};

}  // namespace wtex::capture
