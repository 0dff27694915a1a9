#include "common/brdf/oren_nayar.h"

#include <gtest/gtest.h>

#include "common/brdf/lambert.h"
#include "tests/common/brdf/test_vectors.h"

namespace wtex::brdf {
namespace {
using test::deg;
using test::kN;
using test::spherical;

TEST(OrenNayar, ZeroRoughnessIsLambert) {
  for (float ti : {0.0f, 20.0f, 50.0f, 80.0f})
    for (float tr : {0.0f, 30.0f, 70.0f}) {
      const glm::vec3 l = spherical(deg(ti), 0.3f), v = spherical(deg(tr), 2.1f);
      EXPECT_FLOAT_EQ(oren_nayar(kN, l, v, 0.8f, 0.0f), lambert(kN, l, v, 0.8f));
    }
}

// θ_i = θ_r = 60°, same azimuth, σ = 1:
// A = 1 − 0.5/1.33, B = 0.45/1.09, sin α tan β = sin 60° tan 60° = 1.5.
TEST(OrenNayar, KnownValueAtSixtyDegrees) {
  const double a = 1.0 - 0.5 / 1.33, b = 0.45 / 1.09;
  const double expected = 0.5 * (a + b * 1.5);
  const glm::vec3 l = spherical(deg(60), 0.0f), v = spherical(deg(60), 0.0f);
  EXPECT_NEAR(oren_nayar(kN, l, v, 1.0f, 1.0f), expected, 2e-6);
  // Opposite azimuths: the B term is switched off by max(0, cos Δφ).
  const glm::vec3 v_opp = spherical(deg(60), test::kPi);
  EXPECT_NEAR(oren_nayar(kN, l, v_opp, 1.0f, 1.0f), 0.5 * a, 2e-6);
}

// The BRDF I/cos θ_i is symmetric in L and V (Helmholtz reciprocity).
TEST(OrenNayar, Reciprocity) {
  for (float ti : {10.0f, 40.0f, 75.0f})
    for (float tr : {5.0f, 45.0f, 85.0f})
      for (float dphi : {0.0f, 0.7f, 2.0f}) {
        const glm::vec3 l = spherical(deg(ti), 0.2f), v = spherical(deg(tr), 0.2f + dphi);
        const float f_lv = oren_nayar(kN, l, v, 1.0f, 0.6f) / std::cos(deg(ti));
        const float f_vl = oren_nayar(kN, v, l, 1.0f, 0.6f) / std::cos(deg(tr));
        EXPECT_NEAR(f_lv, f_vl, 1e-5f * std::max(1.0f, f_lv));
      }
}

TEST(OrenNayar, ViewDependentUnlikeLambert) {
  const glm::vec3 l = spherical(deg(45), 0.0f);
  const float near_mirror_side = oren_nayar(kN, l, spherical(deg(60), 0.0f), 1.0f, 1.0f);
  const float overhead = oren_nayar(kN, l, kN, 1.0f, 1.0f);
  EXPECT_GT(near_mirror_side, overhead * 1.05f);
}

}  // namespace
}  // namespace wtex::brdf
