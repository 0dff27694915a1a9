// Depth maps cast rays only from the pixels that can reach the mesh's bounds
// (pixels_reaching): the maps must be exactly those of casting every pixel,
// for views that frame the object, crop it, and sit inside its bounds.
#include <cmath>
#include <limits>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "common/raycast/raycaster.h"
#include "encoder/core/depth_map.h"

namespace wtex::encoder {
namespace {

// A unit cube's six faces (12 triangles), centred at the origin.
Mesh cube() {
  Mesh m;
  for (int c = 0; c < 8; ++c)
    m.positions.push_back({c & 1 ? 0.5f : -0.5f, c & 2 ? 0.5f : -0.5f, c & 4 ? 0.5f : -0.5f});
  m.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
               2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  m.normals.assign(8, glm::vec3(0, 0, 1));  // unused by the ray caster
  return m;
}

// Object -> camera (camera looks along +z) for an eye at `eye` looking at `at`.
glm::dmat4 pose_looking(const glm::dvec3& eye, const glm::dvec3& at) {
  // lookAt gives a camera looking along -z with y up; flip y and z for +z forward, y down.
  const glm::dmat4 look = glm::lookAt(eye, at, glm::dvec3(0, 1, 0));
  glm::dmat4 flip(1.0);
  flip[1][1] = -1.0;
  flip[2][2] = -1.0;
  return flip * look;
}

TEST(DepthMaps, RaysFromThePixelsReachingTheBoundsGiveTheFullMaps) {
  const Mesh mesh = cube();
  auto rc = raycast::Raycaster::build(mesh);
  ASSERT_TRUE(rc.ok()) << rc.error().message();
  const raycast::Raycaster& r = rc.value();
  const RayTrace trace = [&r](const glm::vec3& o, const glm::vec3& d) {
    const raycast::RayHit h = r.intersect(o, d, 0.0f, std::numeric_limits<float>::infinity());
    RayHitInfo info;
    if (h.hit) info = {h.t, h.triangle};
    else info.t = std::numeric_limits<float>::infinity();
    return info;
  };
  const Intrinsics k{120, 120, 40, 30, 80, 60};
  const std::vector<glm::dmat4> poses = {
      pose_looking({0.3, 0.4, 6.0}, {0, 0, 0}),     // small in the frame
      pose_looking({1.2, -0.7, 1.6}, {0.8, 0, 0}),  // close and off centre: cropped by the frame
      pose_looking({0.1, 0.1, 0.2}, {0, 0, -1}),    // inside the bounds: corners behind the camera
      pose_looking({0, 0, 6.0}, {0, 9.0, 0}),       // looking away: nothing in view
  };
  const Bounds bounds = compute_bounds(mesh);
  uint64_t all_rays = 0, bounded_rays = 0;
  const std::vector<DepthMap> all = render_depth_maps(k, poses, trace, 2, nullptr, &all_rays);
  const std::vector<DepthMap> bounded = render_depth_maps(k, poses, trace, 2, &bounds, &bounded_rays);
  ASSERT_EQ(all.size(), bounded.size());
  size_t hits = 0;
  for (size_t v = 0; v < all.size(); ++v) {
    EXPECT_EQ(all[v].face, bounded[v].face) << "view " << v;
    ASSERT_EQ(all[v].z.size(), bounded[v].z.size());
    for (size_t i = 0; i < all[v].z.size(); ++i) {
      ASSERT_TRUE(all[v].z[i] == bounded[v].z[i]) << "view " << v << " pixel " << i;
      hits += std::isfinite(all[v].z[i]) ? 1 : 0;
    }
  }
  EXPECT_GT(hits, 0u);
  EXPECT_EQ(all_rays, 4u * 80u * 60u);
  EXPECT_LT(bounded_rays, all_rays);
  // From inside the bounds every pixel may see the object.
  const PixelRect inside = pixels_reaching(k, poses[2], bounds);
  EXPECT_EQ(inside.x0, 0);
  EXPECT_EQ(inside.y0, 0);
  EXPECT_EQ(inside.x1, 80);
  EXPECT_EQ(inside.y1, 60);
  // Far away the rectangle is a small part of the frame and holds every hit.
  const PixelRect far = pixels_reaching(k, poses[0], bounds);
  EXPECT_LT((far.x1 - far.x0) * (far.y1 - far.y0), 80 * 60 / 2);
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 80; ++x)
      if (std::isfinite(all[0].at(x, y))) {
        EXPECT_TRUE(x >= far.x0 && x < far.x1 && y >= far.y0 && y < far.y1) << x << ", " << y;
      }
}

}  // namespace
}  // namespace wtex::encoder
