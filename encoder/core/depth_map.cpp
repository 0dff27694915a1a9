#include "encoder/core/depth_map.h"

#include <cmath>
#include <limits>

#include "common/core/parallel.h"

namespace wtex::encoder {

std::vector<DepthMap> render_depth_maps(const Intrinsics& k, const std::vector<glm::dmat4>& poses,
                                        const RayTrace& trace, int threads) {
  std::vector<DepthMap> maps(poses.size());
  const int w = k.width, h = k.height;
  for (size_t v = 0; v < poses.size(); ++v) {
    DepthMap& d = maps[v];
    d.width = w;
    d.height = h;
    d.z.assign(static_cast<size_t>(w) * h, std::numeric_limits<float>::infinity());
    d.face.assign(static_cast<size_t>(w) * h, DepthMap::kNoFace);
    // Poses are rigid, so the inverse exists; it maps camera to object.
    const glm::dmat4 inv = glm::inverse(poses[v]);
    const glm::vec3 centre(inv * glm::dvec4(0, 0, 0, 1));
    const glm::dmat3 rot(inv);
    wtex::parallel_for(
        static_cast<size_t>(h),
        [&](size_t y0, size_t y1) {
          for (size_t y = y0; y < y1; ++y)
            for (int x = 0; x < w; ++x) {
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
