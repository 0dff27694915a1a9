#include "common/brdf/ward.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/common/brdf/test_vectors.h"

namespace wtex::brdf {
namespace {
using test::deg;
using test::kN;
using test::kPi;
using test::kX;
using test::kY;
using test::spherical;

TEST(Ward, PeakValueAtNormalIncidence) {
  const float ax = 0.1f, ay = 0.2f;
  EXPECT_NEAR(ward_anisotropic(kN, kX, kY, kN, kN, 1.0f, ax, ay), 1.0f / (4 * kPi * ax * ay), 1e-3f);
}

// Tilting H by δ along X falls off with αx, along Y with αy:
// value ∝ exp(−tan²δ/α²) when L and V are mirror images about H.
TEST(Ward, AnisotropicFalloffAlongEachTangent) {
  const float ax = 0.1f, ay = 0.2f, delta = deg(8);
  for (int axis = 0; axis < 2; ++axis) {
    const float phi = axis == 0 ? 0.0f : kPi / 2;
    // L = V = H tilted by δ: cos θ_i = cos θ_r = cos δ.
    const glm::vec3 d = spherical(delta, phi);
    const float a = axis == 0 ? ax : ay;
    const float t = std::tan(delta);
    const float expected = std::cos(delta) * std::exp(-t * t / (a * a)) / (4 * kPi * ax * ay * std::cos(delta));
    EXPECT_NEAR(ward_anisotropic(kN, kX, kY, d, d, 1.0f, ax, ay), expected, 1e-4f * expected);
  }
  const glm::vec3 along_x = spherical(delta, 0.0f), along_y = spherical(delta, kPi / 2);
  EXPECT_LT(ward_anisotropic(kN, kX, kY, along_x, along_x, 1.0f, ax, ay),
            ward_anisotropic(kN, kX, kY, along_y, along_y, 1.0f, ax, ay));
}

TEST(Ward, SwappingRoughnessEqualsRotatingTheFrame) {
  const glm::vec3 l = spherical(deg(30), 0.4f), v = spherical(deg(35), 3.3f);
  EXPECT_NEAR(ward_anisotropic(kN, kX, kY, l, v, 1.0f, 0.1f, 0.2f),
              ward_anisotropic(kN, kY, -kX, l, v, 1.0f, 0.2f, 0.1f), 1e-5f);
}

TEST(Ward, Reciprocity) {
  for (float ti : {5.0f, 40.0f, 80.0f})
    for (float tr : {15.0f, 60.0f})
      for (float dphi : {0.5f, 3.0f}) {
        const glm::vec3 l = spherical(deg(ti), 0.3f), v = spherical(deg(tr), 0.3f + dphi);
        const float f_lv = ward_anisotropic(kN, kX, kY, l, v, 1.0f, 0.3f, 0.2f) / l.z;
        const float f_vl = ward_anisotropic(kN, kX, kY, v, l, 1.0f, 0.3f, 0.2f) / v.z;
        EXPECT_NEAR(f_lv, f_vl, 1e-5f * std::max(1.0f, f_lv));
      }
}

}  // namespace
}  // namespace wtex::brdf
