// Choosing and applying the Y'CbCr matrix and range (see ycbcr.h).
#include "capture/ycbcr.h"

#include <linux/videodev2.h>

namespace wtex::capture {

Result<YcbcrEncoding> resolve_ycbcr_encoding(const FrameFormat& f) {
  YcbcrEncoding e;
  uint32_t enc = f.ycbcr_enc;
  std::string matrix_reason = "driver ycbcr_enc " + ycbcr_enc_name(enc);
  if (enc == V4L2_YCBCR_ENC_DEFAULT) {
    enc = V4L2_MAP_YCBCR_ENC_DEFAULT(f.colorspace);
    matrix_reason = "ycbcr_enc default, V4L2's default for colorspace " + colorspace_name(f.colorspace);
  }
  switch (enc) {
    case V4L2_YCBCR_ENC_601:
    case V4L2_YCBCR_ENC_XV601:
    case V4L2_YCBCR_ENC_SYCC:
      e.matrix = YcbcrMatrix::Bt601;
      break;
    case V4L2_YCBCR_ENC_709:
    case V4L2_YCBCR_ENC_XV709:
      e.matrix = YcbcrMatrix::Bt709;
      break;
    default:
      return make_error(ErrorCode::Unsupported, "Y'CbCr encoding " + ycbcr_enc_name(enc) + " (" + matrix_reason +
                                                    ") is not supported; only BT.601 and BT.709 are");
  }
  std::string range_reason;
  if (f.quantization == V4L2_QUANTIZATION_FULL_RANGE || f.quantization == V4L2_QUANTIZATION_LIM_RANGE) {
    e.range = f.quantization == V4L2_QUANTIZATION_FULL_RANGE ? YcbcrRange::Full : YcbcrRange::Limited;
    range_reason = "driver quantization " + quantization_name(f.quantization);
  } else if (f.fourcc == V4L2_PIX_FMT_MJPEG) {
    e.range = YcbcrRange::Full;
    range_reason = "quantization default, JFIF full range for MJPG";
  } else {
    e.range = V4L2_MAP_QUANTIZATION_DEFAULT(false, f.colorspace, enc) == V4L2_QUANTIZATION_FULL_RANGE
                  ? YcbcrRange::Full
                  : YcbcrRange::Limited;
    range_reason = "quantization default, V4L2's default for colorspace " + colorspace_name(f.colorspace);
  }
  e.reason = matrix_reason + "; " + range_reason;
  return e;
}

const char* ycbcr_matrix_name(YcbcrMatrix m) { return m == YcbcrMatrix::Bt709 ? "bt709" : "bt601"; }
const char* ycbcr_range_name(YcbcrRange r) { return r == YcbcrRange::Full ? "full" : "limited"; }

YcbcrToRgb::YcbcrToRgb(const YcbcrEncoding& e) {
  // Luma weights of the two standards (BT.601-7 and BT.709-6, section 3).
  const float kr = e.matrix == YcbcrMatrix::Bt709 ? 0.2126f : 0.299f;
  const float kb = e.matrix == YcbcrMatrix::Bt709 ? 0.0722f : 0.114f;
  const float kg = 1.0f - kr - kb;  // 0.7152 or 0.587: never zero
  if (e.range == YcbcrRange::Limited) {
    // 8-bit studio range: Y' 16..235 (219 steps), Cb/Cr 16..240 around 128 (224 steps).
    y_offset_ = 16.0f;
    y_scale_ = 1.0f / 219.0f;
    c_scale_ = 1.0f / 224.0f;
  } else {
    // Full range (JFIF): Y' 0..255, Cb/Cr 0..255 around 128.
    y_offset_ = 0.0f;
    y_scale_ = 1.0f / 255.0f;
    c_scale_ = 1.0f / 255.0f;
  }
  // Pb, Pr span [-0.5, 0.5]: R' = Y' + 2(1-Kr) Pr, B' = Y' + 2(1-Kb) Pb, and
  // G' from Y' = Kr R' + Kg G' + Kb B'.
  r_cr_ = 2.0f * (1.0f - kr);
  b_cb_ = 2.0f * (1.0f - kb);
  g_cb_ = 2.0f * kb * (1.0f - kb) / kg;
  g_cr_ = 2.0f * kr * (1.0f - kr) / kg;
}

}  // namespace wtex::capture
