#include "encoder/core/depth_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/core/parallel.h"

namespace wtex::encoder {

PixelRect pixels_reaching(const Intrinsics& k, const glm::dmat4& pose, const Bounds& bounds) {
  const PixelRect whole{0, 0, k.width, k.height};
  // Widened for the rounding of the projection against the rays' own.
  constexpr double kPad = 2.0;
  double x_lo = std::numeric_limits<double>::infinity(), y_lo = x_lo;
  double x_hi = -x_lo, y_hi = -x_lo;
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 corner(c & 1 ? bounds.max.x : bounds.min.x, c & 2 ? bounds.max.y : bounds.min.y,
                            c & 4 ? bounds.max.z : bounds.min.z);
    const glm::dvec4 p = pose * glm::dvec4(corner, 1.0);
    // At or behind the camera plane the projection is unbounded or flips.
    if (!(p.z > 1e-9) || !std::isfinite(p.x) || !std::isfinite(p.y)) return whole;
    // Pixel x's ray has camera x/z = (x + 0.5 - cx) / fx (render_depth_maps).
    const double x = k.fx * p.x / p.z + k.cx - 0.5, y = k.fy * p.y / p.z + k.cy - 0.5;  // z > 0 checked
    x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
    y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
  }
  auto clamp_to = [](double v, int hi) { return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(hi))); };
  PixelRect r;
  r.x0 = clamp_to(std::floor(x_lo - kPad), k.width);
  r.x1 = clamp_to(std::ceil(x_hi + kPad) + 1.0, k.width);
  r.y0 = clamp_to(std::floor(y_lo - kPad), k.height);
  r.y1 = clamp_to(std::ceil(y_hi + kPad) + 1.0, k.height);
  return r;
}

std::vector<DepthMap> render_depth_maps(const Intrinsics& k, const std::vector<glm::dmat4>& poses,
                                        const RayTrace& trace, int threads, const Bounds* bounds,
                                        uint64_t* rays_cast) {
  std::vector<DepthMap> maps(poses.size());
  if (rays_cast) *rays_cast = 0;
  const int w = k.width, h = k.height;
  for (size_t v = 0; v < poses.size(); ++v) {
    DepthMap& d = maps[v];
    d.width = w;
    d.height = h;
    d.z.assign(static_cast<size_t>(w) * h, std::numeric_limits<float>::infinity());
    d.face.assign(static_cast<size_t>(w) * h, DepthMap::kNoFace);
    const PixelRect rect = bounds ? pixels_reaching(k, poses[v], *bounds) : PixelRect{0, 0, w, h};
    if (rect.x0 >= rect.x1 || rect.y0 >= rect.y1) continue;  // the object is outside this view
    if (rays_cast) *rays_cast += static_cast<uint64_t>(rect.x1 - rect.x0) * static_cast<uint64_t>(rect.y1 - rect.y0);
    // Poses are rigid, so the inverse exists; it maps camera to object.
    const glm::dmat4 inv = glm::inverse(poses[v]);
    const glm::vec3 centre(inv * glm::dvec4(0, 0, 0, 1));
    const glm::dmat3 rot(inv);
    wtex::parallel_for(
        static_cast<size_t>(rect.y1 - rect.y0),
        [&](size_t r0, size_t r1) {
          for (size_t y = rect.y0 + r0; y < rect.y0 + r1; ++y)
            for (int x = rect.x0; x < rect.x1; ++x) {
              // fx, fy > 0 (validated intrinsics), so the ray direction is finite.
              const glm::dvec3 dc((x + 0.5 - k.cx) / k.fx, (static_cast<double>(y) + 0.5 - k.cy) / k.fy, 1.0);
              const double len = glm::length(dc);  // >= 1 because dc.z = 1
              const glm::vec3 dir(rot * (dc / len));
              const RayHitInfo hit = trace(centre, dir);
              // Camera z of the hit: t along a unit ray whose z component is 1/len.
              if (std::isfinite(hit.t)) {
                const size_t i = d.index(x, static_cast<int>(y));
                d.z[i] = static_cast<float>(hit.t / len);
                d.face[i] = hit.face;
              }
            }
        },
        threads);
  }
  return maps;
}

}  // namespace wtex::encoder
