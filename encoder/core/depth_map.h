// Per-view depth maps of the mesh, rendered at the pixel centres of the
// capture camera. The sampler uses them for visibility and to reject
// texels whose bilinear footprint straddles a depth edge (a silhouette, or a
// nearer part of the object): there the interpolated pixel mixes two
// surfaces and no reflection model can explain it.
#pragma once

#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "common/mesh/mesh.h"
#include "common/session/session.h"

namespace wtex::encoder {

struct DepthMap {
  int width = 0, height = 0;
  std::vector<float> z;        // camera-space depth per pixel; +inf where the ray misses the mesh
  std::vector<uint32_t> face;  // triangle seen by the pixel; kNoFace where the ray misses
  static constexpr uint32_t kNoFace = 0xFFFFFFFFu;
  size_t index(int x, int y) const { return static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x); }
  float at(int x, int y) const { return z[index(x, y)]; }
};

struct RayHitInfo {
  float t = 0;       // distance along the unit ray; +inf for a miss
  uint32_t face = DepthMap::kNoFace;
};
// First hit along a unit ray.
using RayTrace = std::function<RayHitInfo(const glm::vec3& origin, const glm::vec3& dir)>;

// The pixels of a view whose rays can reach `bounds` (object space): the
// rectangle around the projections of its eight corners, widened by two
// pixels. A perspective projection keeps a box in front of the camera inside
// the hull of its projected corners, so every ray outside misses the box and
// what it holds. The whole image when a corner is not in front of the camera.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) × [y0, y1)
};
PixelRect pixels_reaching(const Intrinsics& k, const glm::dmat4& pose, const Bounds& bounds);

// One depth map per pose, in parallel over rows. With `bounds` (the mesh's),
// only the pixels that can reach them cast rays (pixels_reaching); the
// others miss by construction. `rays_cast`, when given, receives the count.
std::vector<DepthMap> render_depth_maps(const Intrinsics& k, const std::vector<glm::dmat4>& poses,
                                        const RayTrace& trace, int threads, const Bounds* bounds = nullptr,
                                        uint64_t* rays_cast = nullptr);

}  // namespace wtex::encoder
