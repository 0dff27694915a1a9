#include "common/brdf/lambert.h"

#include <gtest/gtest.h>

#include "tests/common/brdf/test_vectors.h"

namespace wtex::brdf {
namespace {
using test::kN;
using test::kPi;
using test::spherical;

// White furnace: a Lambert surface with K_d = 1 integrates cos θ_i over the
// hemisphere of light directions to π, so ∫ I/π dω = 1.
TEST(Lambert, WhiteFurnaceIntegratesToOne) {
  const glm::vec3 v = spherical(0.3f, 1.0f);
  const int n_theta = 400, n_phi = 200;
  const double d_theta = (kPi / 2) / n_theta, d_phi = (2 * kPi) / n_phi;
  double sum = 0.0;
  for (int i = 0; i < n_theta; ++i) {
    const double theta = (i + 0.5) * d_theta;
    for (int j = 0; j < n_phi; ++j) {
      const double phi = (j + 0.5) * d_phi;
      const glm::vec3 l = spherical(static_cast<float>(theta), static_cast<float>(phi));
      sum += lambert(kN, l, v, 1.0f) / kPi * std::sin(theta) * d_theta * d_phi;
    }
  }
  EXPECT_NEAR(sum, 1.0, 1e-4);
}

TEST(Lambert, EqualsKdCosThetaAtKnownAngles) {
  const glm::vec3 v = kN;
  EXPECT_FLOAT_EQ(lambert(kN, kN, v, 0.7f), 0.7f);
  EXPECT_NEAR(lambert(kN, spherical(test::deg(60), 0.4f), v, 0.7f), 0.35f, 1e-6f);
  EXPECT_NEAR(lambert(kN, spherical(test::deg(45), 2.0f), v, 1.0f), std::sqrt(0.5f), 1e-6f);
}

TEST(Lambert, ZeroWhenLightOrViewBehind) {
  EXPECT_EQ(lambert(kN, spherical(test::deg(100), 0.0f), kN, 1.0f), 0.0f);
  EXPECT_EQ(lambert(kN, kN, spherical(test::deg(95), 0.0f), 1.0f), 0.0f);
  EXPECT_EQ(lambert(kN, test::kX, kN, 1.0f), 0.0f);  // grazing light, N·L = 0 exactly
}

}  // namespace
}  // namespace wtex::brdf
