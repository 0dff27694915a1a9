// Built-in primitives and camera placement.
#include <cmath>

#include <gtest/gtest.h>

#include "simulate/camera_rig.h"
#include "simulate/patterns.h"
#include "simulate/primitives.h"

namespace wtex::sim {
namespace {

void expect_outward_ccw(const Mesh& m, const glm::vec3& centre) {
  ASSERT_TRUE(validate_mesh(m, "test").ok());
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
                    c = m.positions[m.indices[3 * t + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    ASSERT_GT(glm::length(n), 0.0f) << "zero-area triangle " << t;
    ASSERT_GT(glm::dot(n, (a + b + c) / 3.0f - centre), 0.0f) << "triangle " << t << " faces inward";
  }
}

TEST(Primitives, UvSphereIsClosedOutwardAndHasExactNormals) {
  const Mesh m = make_uv_sphere(glm::dvec3(0.5, 0, 0), 2.0, 8, 16);
  expect_outward_ccw(m, glm::vec3(0.5f, 0, 0));
  EXPECT_EQ(m.triangle_count(), 2u * 16 * (8 - 1));
  for (size_t i = 0; i < m.vertex_count(); ++i) {
    EXPECT_NEAR(glm::length(m.positions[i] - glm::vec3(0.5f, 0, 0)), 2.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(m.normals[i], (m.positions[i] - glm::vec3(0.5f, 0, 0)) / 2.0f), 1.0f, 1e-5f);
  }
}

TEST(Primitives, PlaneFacesPlusZWithTopRowAtPlusY) {
  const Mesh m = make_plane(glm::dvec3(0.0), glm::dvec2(2.0, 1.0), 3);
  EXPECT_EQ(m.triangle_count(), 18u);
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
                    c = m.positions[m.indices[3 * t + 2]];
    EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f);
  }
  EXPECT_EQ(m.texcoords[0], glm::vec2(0, 0));
  EXPECT_EQ(m.positions[0], glm::vec3(-1.0f, 0.5f, 0.0f));  // v = 0 at +y
}

TEST(CameraRig, LookAtPoseMapsEyeToOriginAndTargetAhead) {
  const LookAt view{{1, 2, 5}, {0, 1, 0}, {0, 1, 0}};
  const glm::dmat4 pose = look_at_pose(view);
  const glm::dvec4 eye = pose * glm::dvec4(view.eye, 1.0);
  const glm::dvec4 target = pose * glm::dvec4(view.target, 1.0);
  EXPECT_NEAR(glm::length(glm::dvec3(eye)), 0.0, 1e-12);
  EXPECT_NEAR(target.x, 0.0, 1e-12);
  EXPECT_NEAR(target.y, 0.0, 1e-12);
  EXPECT_NEAR(target.z, glm::length(view.eye - view.target), 1e-12);
  // A point above the target (world +y) appears above the centre: camera y < 0.
  EXPECT_LT((pose * glm::dvec4(0, 2, 0, 1)).y, 0.0);
}

TEST(CameraRig, IntrinsicsFromVerticalFieldOfView) {
  const Intrinsics k = make_intrinsics(CameraSpec{640, 480, 90});
  EXPECT_NEAR(k.fy, 240.0, 1e-9);
  EXPECT_DOUBLE_EQ(k.fx, k.fy);
  EXPECT_DOUBLE_EQ(k.cx, 320.0);
  EXPECT_DOUBLE_EQ(k.cy, 240.0);
}

TEST(Patterns, WeightsAreInUnitRangeAndHeartIsInsideTheTile) {
  for (Pattern p : {Pattern::Constant, Pattern::Checker, Pattern::Stripes, Pattern::Heart, Pattern::Noise})
    for (float u = 0.01f; u < 1.0f; u += 0.097f)
      for (float v = 0.01f; v < 1.0f; v += 0.089f) {
        const float w = pattern_weight(p, 3.0f, u, v);
        EXPECT_GE(w, 0.0f);
        EXPECT_LE(w, 1.0f);
      }
  EXPECT_EQ(pattern_weight(Pattern::Heart, 1.0f, 0.5f, 0.5f), 1.0f);   // centre
  EXPECT_EQ(pattern_weight(Pattern::Heart, 1.0f, 0.02f, 0.98f), 0.0f); // corner
  EXPECT_NE(pattern_weight(Pattern::Checker, 2.0f, 0.25f, 0.25f), pattern_weight(Pattern::Checker, 2.0f, 0.75f, 0.25f));
}

}  // namespace
}  // namespace wtex::sim
