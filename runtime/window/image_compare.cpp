#include "runtime/window/image_compare.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wtex::runtime::window {

namespace {
Status check_shapes(const ImageF& a, const ImageF& r, const ImageF& m) {
  if (a.width != r.width || a.height != r.height || a.width != m.width || a.height != m.height || a.channels < 3 ||
      r.channels < 3 || m.channels < 1)
    return make_error(ErrorCode::InvalidArgument, "image comparison needs RGB images and a mask of one size");
  return ok_status();
}
float clamp01(float v) { return std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f; }
}  // namespace

Result<Comparison> compare_images(const ImageF& a, const ImageF& r, const ImageF& m) {
  WTEX_TRY(check_shapes(a, r, m));
  double sum = 0;
  uint64_t n = 0;
  for (size_t i = 0; i < a.pixel_count(); ++i) {
    if (!(m.data[i * m.channels] > 0.5f)) continue;
    for (int c = 0; c < 3; ++c) {
      const double d = double(clamp01(a.data[i * a.channels + c])) - clamp01(r.data[i * r.channels + c]);
      sum += d * d;
    }
    ++n;
  }
  if (n == 0) return make_error(ErrorCode::InvalidArgument, "no covered pixel to compare");
  Comparison out;
  out.pixels = n;
  out.mse = sum / (3.0 * double(n));  // n > 0 checked above
  // log10 of 0 is -inf: identical images have infinite PSNR.
  out.psnr_db = out.mse > 0 ? -10.0 * std::log10(out.mse) : std::numeric_limits<double>::infinity();
  return out;
}

Result<ImageF> error_heat_map(const ImageF& a, const ImageF& r, const ImageF& m, float full_scale) {
  WTEX_TRY(check_shapes(a, r, m));
  if (!(full_scale > 0)) return make_error(ErrorCode::InvalidArgument, "heat map scale must be positive");
  ImageF out(a.width, a.height, 3);
  for (size_t i = 0; i < a.pixel_count(); ++i) {
    float* o = &out.data[i * 3];
    if (!(m.data[i * m.channels] > 0.5f)) {
      o[0] = o[1] = o[2] = 0.02f;
      continue;
    }
    float e = 0;
    for (int c = 0; c < 3; ++c) e += std::abs(clamp01(a.data[i * a.channels + c]) - clamp01(r.data[i * r.channels + c]));
    const float t = std::clamp(e / 3.0f / full_scale, 0.0f, 1.0f);  // full_scale > 0 checked
    // Three linear segments: black→blue, blue→red, red→yellow.
    if (t < 1.0f / 3) {
      o[0] = 0, o[1] = 0, o[2] = 3 * t;
    } else if (t < 2.0f / 3) {
      const float u = 3 * t - 1;
      o[0] = u, o[1] = 0, o[2] = 1 - u;
    } else {
      const float u = 3 * t - 2;
      o[0] = 1, o[1] = u, o[2] = 0;
    }
  }
  return out;
}

}  // namespace wtex::runtime::window
