#include "encoder/core/separation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace wtex::encoder;

namespace {
// Malus's law for a diffuse part id and a specular part is polarized at phi.
float observe(float id, float is, double theta_deg, double phi_deg) {
  const double d = (theta_deg - phi_deg) * std::numbers::pi / 180.0;
  return static_cast<float>(id / 2 + is * std::cos(d) * std::cos(d));
}
}  // namespace

TEST(Separation, TwoAnglesFollowEquationsSixAndSeven) {
  auto s = PolarizerSeparator::make({0, 90});
  ASSERT_TRUE(s.ok());
  float v[2] = {observe(0.6f, 0.3f, 0, 0), observe(0.6f, 0.3f, 90, 0)};
  Separated r = s->separate(v);
  EXPECT_NEAR(r.diffuse, 0.6f, 1e-6f);
  EXPECT_NEAR(r.specular, 0.3f, 1e-6f);
  // Swapped order gives the same split; noise with I_max < I_min clamps I_s to 0.
  float w[2] = {v[1], v[0]};
  EXPECT_NEAR(s->separate(w).specular, 0.3f, 1e-6f);
  float flat[2] = {0.5f, 0.5f};
  EXPECT_EQ(s->separate(flat).specular, 0.0f);
}

TEST(Separation, ThreeOrMoreAnglesRecoverAnyPolarizationPhase) {
  auto s = PolarizerSeparator::make({0, 45, 90, 135});
  ASSERT_TRUE(s.ok());
  for (double phi : {0.0, 17.0, 60.0, 133.0}) {
    float v[4];
    for (int k = 0; k < 4; ++k) v[k] = observe(0.4f, 0.25f, 45.0 * k, phi);
    Separated r = s->separate(v);
    EXPECT_NEAR(r.diffuse, 0.4f, 1e-5f) << phi;
    EXPECT_NEAR(r.specular, 0.25f, 1e-5f) << phi;
  }
}

TEST(Separation, RejectsAnglesThatCannotSeparate) {
  EXPECT_FALSE(PolarizerSeparator::make({0}).ok());
  EXPECT_FALSE(PolarizerSeparator::make({0, 45}).ok());
  EXPECT_FALSE(PolarizerSeparator::make({0, 180, 360}).ok());
  EXPECT_TRUE(PolarizerSeparator::make({0, 60, 120}).ok());
}
