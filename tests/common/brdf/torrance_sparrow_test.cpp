#include "common/brdf/torrance_sparrow.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "common/brdf/fresnel.h"
#include "common/brdf/geometric_attenuation.h"
#include "tests/common/brdf/test_vectors.h"

namespace wtex::brdf {
namespace {
using test::deg;
using test::kN;
using test::spherical;

// L and V in the xz-plane, symmetric about a half vector tilted by `alpha`
// from N, each `beta` away from H.
void symmetric_pair(float alpha, float beta, glm::vec3& l, glm::vec3& v) {
  l = spherical(alpha + beta, 0.0f);
  const float tv = alpha - beta;
  v = tv >= 0 ? spherical(tv, 0.0f) : spherical(-tv, test::kPi);
}

TEST(TorranceSparrowSimple, PeakEqualsKsAtMirrorDirection) {
  glm::vec3 l, v;
  symmetric_pair(0.0f, deg(30), l, v);
  EXPECT_FLOAT_EQ(torrance_sparrow_simple(kN, l, v, 0.6f, 0.2f), 0.6f);
}

TEST(TorranceSparrowSimple, GaussianFalloffAtKnownAngles) {
  const float sigma = 0.15f;
  for (float alpha : {0.05f, 0.15f, 0.3f}) {
    glm::vec3 l, v;
    symmetric_pair(alpha, deg(25), l, v);
    const float expected = std::exp(-alpha * alpha / (2 * sigma * sigma));
    EXPECT_NEAR(torrance_sparrow_simple(kN, l, v, 1.0f, sigma), expected, 1e-5f);
  }
}

// atan2 keeps tiny α accurate: acos(N·H) would round N·H to 1 and return 0.
TEST(TorranceSparrowSimple, TinyAlphaResolvedWithNarrowLobe) {
  const float alpha = 2e-4f, sigma = 1e-4f;
  glm::vec3 l, v;
  symmetric_pair(alpha, deg(20), l, v);
  EXPECT_NEAR(torrance_sparrow_simple(kN, l, v, 1.0f, sigma), std::exp(-2.0f), 2e-2f);
}

TEST(Fresnel, NormalAndGrazingIncidence) {
  EXPECT_NEAR(fresnel_dielectric(1.0f, 1.5f), 0.04f, 1e-6f);
  EXPECT_NEAR(fresnel_dielectric(0.0f, 1.5f), 1.0f, 1e-6f);
  // Monotone increase towards grazing.
  EXPECT_LT(fresnel_dielectric(0.8f, 1.5f), fresnel_dielectric(0.3f, 1.5f));
}

TEST(GeometricAttenuation, OneAtNormalIncidenceAndBounded) {
  EXPECT_FLOAT_EQ(geometric_attenuation(1.0f, 1.0f, 1.0f, 1.0f), 1.0f);
  EXPECT_EQ(geometric_attenuation(1.0f, 1.0f, 1.0f, 0.0f), 0.0f);
  // Grazing view: masking 2(N·H)(N·V)/(V·H) is small.
  EXPECT_NEAR(geometric_attenuation(0.9f, 0.05f, 0.9f, 0.5f), 2 * 0.9f * 0.05f / 0.5f, 1e-6f);
}

TEST(TorranceSparrowFull, MatchesEquationNineAtKnownAngle) {
  glm::vec3 l, v;
  symmetric_pair(deg(10), deg(30), l, v);  // θ_i = 40°, θ_r = 20°, V·H = cos 30°
  const float sigma = 0.3f, eta = 1.5f;
  const glm::vec3 h = glm::normalize(l + v);
  const float nh = h.z, nv = v.z, nl = l.z, vh = std::cos(deg(30));
  const float g = std::min({1.0f, 2 * nh * nv / vh, 2 * nh * nl / vh});
  const float f = fresnel_dielectric(vh, eta);
  const float expected = f * g * 1.0f / nv * std::exp(-deg(10) * deg(10) / (2 * sigma * sigma));
  EXPECT_NEAR(torrance_sparrow_full(kN, l, v, 1.0f, sigma, eta), expected, 1e-6f);
}

// BRDF = I/cos θ_i is symmetric in L and V.
TEST(TorranceSparrowFull, Reciprocity) {
  for (float ti : {5.0f, 35.0f, 70.0f, 88.0f})
    for (float tr : {10.0f, 50.0f, 85.0f}) {
      const glm::vec3 l = spherical(deg(ti), 0.1f), v = spherical(deg(tr), 2.9f);
      const float f_lv = torrance_sparrow_full(kN, l, v, 1.0f, 0.4f, 1.5f) / l.z;
      const float f_vl = torrance_sparrow_full(kN, v, l, 1.0f, 0.4f, 1.5f) / v.z;
      EXPECT_NEAR(f_lv, f_vl, 1e-4f * std::max(1.0f, f_lv));
    }
}

}  // namespace
}  // namespace wtex::brdf
