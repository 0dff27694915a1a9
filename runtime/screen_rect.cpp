#include "runtime/screen_rect.h"

#include <algorithm>
#include <cmath>

namespace wtex::runtime {

PixelRect full_rect(uint32_t width, uint32_t height) { return {0, 0, width, height}; }

PixelRect unite(const PixelRect& a, const PixelRect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

PixelRect project_box(const float m[16], const std::array<float, 3>& lo, const std::array<float, 3>& hi, uint32_t width,
                      uint32_t height, uint32_t margin) {
  double x_min = INFINITY, y_min = INFINITY, x_max = -INFINITY, y_max = -INFINITY;
  for (int corner = 0; corner < 8; ++corner) {
    const double p[3] = {(corner & 1) ? hi[0] : lo[0], (corner & 2) ? hi[1] : lo[1], (corner & 4) ? hi[2] : lo[2]};
    double clip[4];
    for (int r = 0; r < 4; ++r) clip[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];  // column-major
    // Division guard: a corner at or behind the camera plane has no finite
    // projection, and the box's image is then not bounded by the corners'.
    if (!(clip[3] > 1e-6)) return full_rect(width, height);
    const double x = (clip[0] / clip[3] + 1.0) * 0.5 * width;
    const double y = (clip[1] / clip[3] + 1.0) * 0.5 * height;
    if (!std::isfinite(x) || !std::isfinite(y)) return full_rect(width, height);
    x_min = std::min(x_min, x);
    x_max = std::max(x_max, x);
    y_min = std::min(y_min, y);
    y_max = std::max(y_max, y);
  }
  // The box's image is convex and holds every fragment of the mesh; the
  // margin covers rounding of the rasterizer's pixel centres.
  auto clamp_to = [](double v, uint32_t n) { return uint32_t(std::clamp(v, 0.0, double(n))); };
  PixelRect r{clamp_to(std::floor(x_min) - margin, width), clamp_to(std::floor(y_min) - margin, height),
              clamp_to(std::ceil(x_max) + margin, width), clamp_to(std::ceil(y_max) + margin, height)};
  if (r.empty()) return {};
  return r;
}

}  // namespace wtex::runtime
