// The Embree ray caster on an analytic sphere.
#include <gtest/gtest.h>

#include <cmath>

#include "common/raycast/raycaster.h"

namespace wtex::raycast {
namespace {

// A UV sphere of radius 1 about the origin, so that the hit distance is
// known analytically.
Mesh unit_sphere(int rings, int segments) {
  Mesh m;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s <= segments; ++s) {
      const double th = M_PI * r / rings, ph = 2 * M_PI * s / segments;
      const glm::vec3 p(static_cast<float>(std::sin(th) * std::sin(ph)), static_cast<float>(std::cos(th)),
                        static_cast<float>(std::sin(th) * std::cos(ph)));
      m.positions.push_back(p);
      m.normals.push_back(p);
    }
  const uint32_t row = static_cast<uint32_t>(segments + 1);
  for (uint32_t r = 0; r < static_cast<uint32_t>(rings); ++r)
    for (uint32_t s = 0; s < static_cast<uint32_t>(segments); ++s) {
      const uint32_t a = r * row + s, b = a + row;
      m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  return m;
}

TEST(Raycaster, HitsSphereAtAnalyticDistanceAndMissesBeside) {
  auto rc = Raycaster::build(unit_sphere(64, 128));
  ASSERT_TRUE(rc.ok()) << rc.error().message();
  const RayHit hit = rc.value().intersect({0, 0, 5}, {0, 0, -1}, 0.0f, 100.0f);
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.t, 4.0f, 1e-3f);
  EXPECT_FALSE(rc.value().intersect({0, 1.5f, 5}, {0, 0, -1}, 0.0f, 100.0f).hit);
  EXPECT_TRUE(rc.value().occluded({0, 0, 5}, {0, 0, -1}, 0.0f, 100.0f));
  EXPECT_FALSE(rc.value().occluded({0, 0, 5}, {0, 0, -1}, 0.0f, 3.9f));  // segment ends before the sphere
}

}  // namespace
}  // namespace wtex::raycast
