#include "runtime/frame_upscale.h"

#include <algorithm>
#include <cmath>

namespace wtex::runtime {

ImageF upscale_bilinear(const ImageF& src, int rendered_w, int rendered_h, int out_w, int out_h) {
  ImageF out(out_w, out_h, src.channels);
  const int rw = std::clamp(rendered_w, 1, src.width), rh = std::clamp(rendered_h, 1, src.height);
  // out_w, out_h >= 1 for any image that has pixels to fill.
  const double sx = double(rw) / std::max(out_w, 1), sy = double(rh) / std::max(out_h, 1);
  for (int y = 0; y < out_h; ++y) {
    const double fy = std::clamp((y + 0.5) * sy - 0.5, 0.0, double(rh - 1));
    const int y0 = int(fy), y1 = std::min(y0 + 1, rh - 1);
    const double ty = fy - y0;
    for (int x = 0; x < out_w; ++x) {
      const double fx = std::clamp((x + 0.5) * sx - 0.5, 0.0, double(rw - 1));
      const int x0 = int(fx), x1 = std::min(x0 + 1, rw - 1);
      const double tx = fx - x0;
      for (int k = 0; k < src.channels; ++k) {
        const double top = (1 - tx) * src.at(x0, y0, k) + tx * src.at(x1, y0, k);
        const double bottom = (1 - tx) * src.at(x0, y1, k) + tx * src.at(x1, y1, k);
        out.at(x, y, k) = float((1 - ty) * top + ty * bottom);
      }
    }
  }
  return out;
}

}  // namespace wtex::runtime
