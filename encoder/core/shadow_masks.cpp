#include "encoder/core/shadow_masks.h"

#include <atomic>
#include <cmath>

#include <glm/geometric.hpp>

#include "common/core/parallel.h"

namespace wtex::encoder {

namespace {
// Where parts of a mesh interpenetrate or nearly touch (on the Duck, two
// faces of another part cut in just above the head's surface), whether a point is lit
// depends on how far above the surface its shadow ray starts: rays from
// 1e-5 and from 1e-4 of the object size disagree over whole rows of
// pixels, and which one wtex-simulate (or a real light of finite size)
// follows is not knowable here. A pixel counts as lit only when the rays
// from both offsets, ray_offset and this many times it, reach the light.
constexpr float kFarOffsetFactor = 100.0f;
}  // namespace

ShadowMasks render_shadow_masks(const SamplerSetup& s, const CaptureGrid& grid, const std::vector<DepthMap>& depth,
                        int threads) {
  ShadowMasks out;
  const Intrinsics& k = s.intrinsics;
  out.width = k.width;
  out.height = k.height;
  out.lit.resize(grid.size());
  const std::vector<glm::vec3>& face_normals = s.geometry->face_normal;
  std::atomic<uint64_t> rays{0};
  for (size_t g = 0; g < grid.size(); ++g) {
    const size_t view = grid.points[g].view;
    const DepthMap& d = depth[view];
    std::vector<uint8_t>& lit = out.lit[g];
    lit.assign(static_cast<size_t>(d.width) * static_cast<size_t>(d.height), 0);
    // Poses are rigid, so the inverse exists; it maps camera to object.
    const glm::dmat4 to_object = glm::inverse(s.view_poses[view]);
    const std::vector<LightSample>& lights = s.lights[g];
    wtex::parallel_for(
        static_cast<size_t>(d.height),
        [&](size_t y0, size_t y1) {
          uint64_t local = 0;
          for (size_t y = y0; y < y1; ++y)
            for (int x = 0; x < d.width; ++x) {
              const size_t i = d.index(x, static_cast<int>(y));
              if (d.face[i] >= face_normals.size()) continue;  // background: never part of a valid footprint
              const double z = d.z[i];
              // fx, fy > 0 (validated intrinsics); the camera point at depth z on the pixel's ray.
              const glm::dvec3 pc((x + 0.5 - k.cx) / k.fx * z, (static_cast<double>(y) + 0.5 - k.cy) / k.fy * z, z);
              const glm::vec3 p(to_object * glm::dvec4(pc, 1.0));
              const glm::vec3 fn = face_normals[d.face[i]];
              const glm::vec3 origin = p + s.ray_offset * fn;
              const glm::vec3 far_origin = p + kFarOffsetFactor * s.ray_offset * fn;
              bool blocked = false;
              for (const LightSample& l : lights) {
                const glm::vec3 to_l = l.position - p;
                const float dl = glm::length(to_l);
                if (!(dl > 2 * s.ray_offset)) continue;  // light at the surface: nothing to block
                // Behind the triangle: its own surface blocks the light.
                if (!(glm::dot(fn, to_l) > 0.0f)) {
                  blocked = true;
                  break;
                }
                ++local;
                if (s.occluded(origin, to_l / dl, dl - 2 * s.ray_offset)) {
                  blocked = true;
                  break;
                }
                // Lit from just above the surface; also from a little higher
                // (see kFarOffsetFactor), or the pixel's shadow state is not
                // decided by the geometry but by a renderer's ray offset.
                if (!(dl > 2 * kFarOffsetFactor * s.ray_offset)) continue;  // light that close: the first ray decides
                ++local;
                if (s.occluded(far_origin, to_l / dl, dl - 2 * kFarOffsetFactor * s.ray_offset)) {
                  blocked = true;
                  break;
                }
              }
              lit[i] = blocked ? 0 : 1;
            }
          rays += local;
        },
        threads);
  }
  out.rays = rays;
  return out;
}

}  // namespace wtex::encoder
