// TurboJPEG 2.x: header, then tjDecompressToYUVPlanes into our own buffers.
#include "capture/mjpeg_planes.h"

#include <turbojpeg.h>

#include <climits>

#include "common/image/image.h"

namespace wtex::capture {

MjpegPlaneDecoder::MjpegPlaneDecoder() : handle_(tjInitDecompress()) {}

MjpegPlaneDecoder::~MjpegPlaneDecoder() {
  if (handle_) tjDestroy(static_cast<tjhandle>(handle_));
}

Result<YcbcrPlanes> MjpegPlaneDecoder::decode(const uint8_t* data, size_t bytes, const std::string& what) {
  auto h = static_cast<tjhandle>(handle_);
  if (!h) return make_error(ErrorCode::Io, what + ": cannot create a libjpeg-turbo decompressor");
  if (bytes == 0 || bytes > static_cast<size_t>(ULONG_MAX >> 1))
    return make_error(ErrorCode::InvalidData, what + ": empty MJPG frame");
  int w = 0, hgt = 0, subsamp = 0, colorspace = 0;
  if (tjDecompressHeader3(h, data, static_cast<unsigned long>(bytes), &w, &hgt, &subsamp, &colorspace) != 0)
    return make_error(ErrorCode::InvalidData,
                      what + ": not a decodable JPEG frame: " + std::string(tjGetErrorStr2(h)));
  WTEX_TRY(check_image_shape(w, hgt, 3, what));
  if (colorspace != TJCS_YCbCr && colorspace != TJCS_GRAY)
    return make_error(ErrorCode::Unsupported,
                      what + ": JPEG colour space " + std::to_string(colorspace) + " (only Y'CbCr and grey are read)");
  if (subsamp < 0 || subsamp >= TJ_NUMSAMP)
    return make_error(ErrorCode::Unsupported, what + ": unknown JPEG chroma subsampling");
  YcbcrPlanes p;
  p.width = w;
  p.height = hgt;
  p.gray = colorspace == TJCS_GRAY;
  // tjMCUWidth/Height are 8 * the subsampling factor of each mode.
  p.h_sub = p.gray ? 1 : tjMCUWidth[subsamp] / 8;
  p.v_sub = p.gray ? 1 : tjMCUHeight[subsamp] / 8;
  p.y_stride = tjPlaneWidth(0, w, subsamp);
  p.y.resize(static_cast<size_t>(p.y_stride) * static_cast<size_t>(tjPlaneHeight(0, hgt, subsamp)));
  unsigned char* planes[3] = {p.y.data(), nullptr, nullptr};
  int strides[3] = {p.y_stride, 0, 0};
  if (!p.gray) {
    p.c_stride = tjPlaneWidth(1, w, subsamp);
    const size_t csize = static_cast<size_t>(p.c_stride) * static_cast<size_t>(tjPlaneHeight(1, hgt, subsamp));
    p.cb.resize(csize);
    p.cr.resize(csize);
    planes[1] = p.cb.data();
    planes[2] = p.cr.data();
    strides[1] = strides[2] = p.c_stride;
  }
  // Accurate DCT: the inverse DCT must not add its own error to measurements.
  // Stop on warnings: a corrupt frame would otherwise decode with grey blocks.
  if (tjDecompressToYUVPlanes(h, data, static_cast<unsigned long>(bytes), planes, w, strides, hgt,
                              TJFLAG_ACCURATEDCT | TJFLAG_STOPONWARNING) != 0)
    return make_error(ErrorCode::InvalidData, what + ": JPEG decoding failed: " + std::string(tjGetErrorStr2(h)));
  return p;
}

}  // namespace wtex::capture
