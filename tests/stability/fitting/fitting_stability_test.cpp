// Stability suite, fitting (docs/stability.md): the Lambert solve, the
// global Torrance–Sparrow fit and the polarizer separation on degenerate
// data. Each case fails on NaN, Inf, or an answer outside its tolerance.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "encoder/core/lambert_fit.h"
#include "encoder/core/reflection_model.h"
#include "encoder/core/separation.h"
#include "encoder/core/specular_fit.h"

namespace wtex::encoder {
namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void expect_sane(const SpecularFit& f, const SpecularFitOptions& o = {}) {
  EXPECT_TRUE(finite(f.ks));
  EXPECT_TRUE(std::isfinite(f.sigma));
  EXPECT_TRUE(std::isfinite(f.initial_rms));
  EXPECT_TRUE(std::isfinite(f.final_rms));
  EXPECT_GE(f.sigma, o.sigma_min);
  EXPECT_LE(f.sigma, o.sigma_max);
  EXPECT_GE(f.ks.r, 0.0);
  EXPECT_GE(f.ks.g, 0.0);
  EXPECT_GE(f.ks.b, 0.0);
  if (!f.has_specular) {
    EXPECT_EQ(f.ks, glm::dvec3(0.0));
  }
}

// n single-light samples at angles `alphas` (cycled), weight w, value
// ks·exp(−α²/2σ²) + noise (clamped at 0, as separation clamps I_s).
SpecularProblem lobe(const std::vector<double>& alphas, int n, glm::dvec3 ks, double sigma, double noise, float w,
                     unsigned seed) {
  SpecularProblem p;
  std::mt19937 rng(seed);
  std::normal_distribution<double> nd(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    const double a = alphas[size_t(i) % alphas.size()];
    SpecularSample s;
    s.first_term = uint32_t(p.terms.size());
    s.term_count = 1;
    p.terms.push_back({float(a), glm::vec3(w)});
    const double e = std::exp(-a * a / (2 * sigma * sigma));
    for (int c = 0; c < 3; ++c) s.specular[c] = float(std::max(0.0, w * ks[c] * e + noise * nd(rng)));
    p.samples.push_back(s);
  }
  return p;
}

std::vector<double> spread(int n, double max_alpha) {
  std::vector<double> a;
  for (int i = 0; i < n; ++i) a.push_back(max_alpha * (i + 0.5) / n);
  return a;
}

// ---------------------------------------------------------------- Lambert

TEST(FittingStability, AllBlackTexelGivesExactlyZeroAlbedo) {
  LambertAccumulator acc;
  for (int i = 0; i < 20; ++i) acc.add(glm::vec3(0.0f), glm::vec3(0.1f + 0.04f * i));
  const LambertTexel t = solve_lambert(acc);
  EXPECT_TRUE(t.measured);
  EXPECT_EQ(t.kd, glm::vec3(0.0f));
}

TEST(FittingStability, SaturatedValuesGiveAFiniteAlbedo) {
  // Values at the top of the range (1.0, and an HDR 1e30) with tiny and huge
  // shading: the double accumulators neither overflow nor lose the ratio.
  for (float value : {1.0f, 1e30f})
    for (float shading : {1e-3f, 1.0f, 1e15f}) {
      LambertAccumulator acc;
      for (int i = 0; i < 36; ++i) acc.add(glm::vec3(value), glm::vec3(shading));
      const LambertTexel t = solve_lambert(acc);
      ASSERT_TRUE(finite(t.kd));
      EXPECT_NEAR(t.kd.r / (double(value) / shading), 1.0, 1e-6) << value << " / " << shading;
    }
  // An albedo beyond the fp32 range (1e30 seen under a shading of 1e-20) is
  // clamped to the largest float, not stored as Inf.
  LambertAccumulator acc;
  acc.add(glm::vec3(1e30f), glm::vec3(1e-20f));
  const LambertTexel t = solve_lambert(acc);
  ASSERT_TRUE(finite(t.kd));
  EXPECT_EQ(t.kd.r, std::numeric_limits<float>::max());
}

TEST(FittingStability, SingleValidViewSolvesExactly) {
  LambertAccumulator acc;
  acc.add(glm::vec3(0.3f, 0.2f, 0.1f), glm::vec3(0.5f));
  const LambertTexel t = solve_lambert(acc);
  EXPECT_NEAR(t.kd.r, 0.6f, 1e-6f);
  EXPECT_NEAR(t.kd.b, 0.2f, 1e-6f);
  // One view with no light on the texel: unobservable, K_d = 0, no 0/0.
  LambertAccumulator dark;
  dark.add(glm::vec3(0.3f), glm::vec3(0.0f));
  EXPECT_EQ(solve_lambert(dark).kd, glm::vec3(0.0f));
}

TEST(FittingStability, NeverVisibleTexelsAreFilledWithFiniteValues) {
  const int m = 4;
  const size_t per = size_t(m) * m;
  std::vector<LambertTexel> texels(3 * per);
  std::vector<bool> usable(3 * per, true);
  // Face 0 has two measured texels, face 1 none, face 2 is never visible
  // anywhere either.
  texels[0] = {glm::vec3(0.2f), true};
  texels[5] = {glm::vec3(0.4f), true};
  const size_t filled = fill_unmeasured_texels(texels, usable, m);
  EXPECT_EQ(filled, 3 * per - 2);
  for (const LambertTexel& t : texels) {
    ASSERT_TRUE(finite(t.kd));
    EXPECT_GE(t.kd.r, 0.2f - 1e-6f);
    EXPECT_LE(t.kd.r, 0.4f + 1e-6f);
  }
  // Nothing measured at all: every texel is 0, not NaN from an empty mean.
  std::vector<LambertTexel> none(2 * per);
  std::vector<bool> all(2 * per, true);
  fill_unmeasured_texels(none, all, m);
  for (const LambertTexel& t : none) EXPECT_EQ(t.kd, glm::vec3(0.0f));
}

TEST(FittingStability, NoiseOnlyDiffuseGivesNonNegativeFiniteAlbedo) {
  std::mt19937 rng(7);
  std::normal_distribution<float> nd(0.0f, 0.01f);
  for (int texel = 0; texel < 200; ++texel) {
    LambertAccumulator acc;
    for (int i = 0; i < 36; ++i) acc.add(glm::vec3(nd(rng), nd(rng), nd(rng)), glm::vec3(0.2f + 0.02f * i));
    const LambertTexel t = solve_lambert(acc);
    ASSERT_TRUE(finite(t.kd));
    EXPECT_GE(std::min({t.kd.r, t.kd.g, t.kd.b}), 0.0f);  // albedo clamped at 0
    EXPECT_LT(std::max({t.kd.r, t.kd.g, t.kd.b}), 0.05f);  // ~5 noise sigmas / mean shading
  }
}

// ---------------------------------------------------------------- specular

TEST(FittingStability, NoSpecularLightReportsZeroNotDivergence) {
  // Exactly zero, and rounding-level dust below the 1e-6 signal floor.
  for (double dust : {0.0, 1e-9, 5e-7}) {
    SpecularProblem p = lobe(spread(50, 0.8), 2000, glm::dvec3(0.0), 0.1, dust, 1.0f, 3);
    const SpecularFit f = fit_specular(p);
    expect_sane(f);
    EXPECT_FALSE(f.has_specular) << dust;
    EXPECT_EQ(f.ks, glm::dvec3(0.0)) << dust;
    EXPECT_FALSE(f.sigma_determined) << dust;
  }
  // No light reaches any sample either (all weights 0).
  SpecularProblem dark = lobe(spread(10, 0.5), 100, glm::dvec3(0.0), 0.1, 0.0, 0.0f, 4);
  const SpecularFit f = fit_specular(dark);
  expect_sane(f);
  EXPECT_FALSE(f.has_specular);
}

TEST(FittingStability, NoSpecularLightThroughSeparationReportsZero) {
  // Unpolarized (purely diffuse) light seen through 2, 3 and 4 polarizer
  // angles, at intensities from 1e-3 to 1e4: the separated I_s is rounding
  // dust at most, and the lobe fit then reports K_s = 0.
  for (const std::vector<double>& angles :
       {std::vector<double>{0, 90}, std::vector<double>{0, 60, 120}, std::vector<double>{0, 45, 90, 135}}) {
    auto sep = PolarizerSeparator::make(angles);
    ASSERT_TRUE(sep.ok());
    SpecularProblem p;
    for (int i = 0; i < 400; ++i) {
      const float value = float(std::pow(10.0, -3.0 + 7.0 * i / 400));
      std::vector<float> v(angles.size(), value);
      const Separated s = sep->separate(v.data());
      ASSERT_TRUE(std::isfinite(s.diffuse) && std::isfinite(s.specular));
      EXPECT_NEAR(s.diffuse, 2 * value, 2 * value * 1e-6);
      EXPECT_LE(std::fabs(s.specular), value * 1e-9) << angles.size() << " angles, value " << value;
      SpecularSample ss;
      ss.specular = glm::vec3(s.specular);
      ss.first_term = uint32_t(p.terms.size());
      ss.term_count = 1;
      p.terms.push_back({float(0.002 * i), glm::vec3(1.0f)});
      p.samples.push_back(ss);
    }
    const SpecularFit f = fit_specular(p);
    expect_sane(f);
    EXPECT_FALSE(f.has_specular) << angles.size() << " angles";
  }
}

TEST(FittingStability, SeparationOfBlackSaturatedAndNoiseIsFinite) {
  for (const std::vector<double>& angles : {std::vector<double>{0, 90}, std::vector<double>{0, 60, 120}}) {
    auto sep = PolarizerSeparator::make(angles);
    ASSERT_TRUE(sep.ok());
    std::vector<float> black(angles.size(), 0.0f), sat(angles.size(), 1.0f);
    EXPECT_EQ(sep->separate(black.data()).diffuse, 0.0f);
    EXPECT_EQ(sep->separate(black.data()).specular, 0.0f);
    EXPECT_NEAR(sep->separate(sat.data()).diffuse, 2.0f, 1e-6f);
    EXPECT_NEAR(sep->separate(sat.data()).specular, 0.0f, 1e-6f);
    std::mt19937 rng(11);
    std::normal_distribution<float> nd(0.0f, 0.01f);
    for (int i = 0; i < 1000; ++i) {
      std::vector<float> v(angles.size());
      for (float& x : v) x = nd(rng);
      const Separated s = sep->separate(v.data());
      ASSERT_TRUE(std::isfinite(s.diffuse) && std::isfinite(s.specular));
      EXPECT_GE(s.specular, 0.0f);  // an amplitude is never negative
    }
  }
}

TEST(FittingStability, SingleValidViewSpecularFitReproducesTheSample) {
  SpecularProblem p = lobe({0.05}, 1, glm::dvec3(0.5, 0.4, 0.3), 0.1, 0.0, 1.0f, 5);
  const SpecularFit f = fit_specular(p);
  expect_sane(f);
  ASSERT_TRUE(f.has_specular);
  // One sample cannot fix σ, but the lobe must explain the sample.
  EXPECT_LE(std::sqrt(specular_sse(p, f.ks, f.sigma)), 1e-4 * 0.5);
}

TEST(FittingStability, EverySampleAtOneAngleIsCollinearButFinite) {
  // The log-linear initialisation regresses ln I_s on α²: with one α its
  // design is singular. Also α = 0 exactly (every sample at the lobe peak,
  // where ∂/∂σ vanishes) and the same with noise.
  for (double a : {0.0, 0.1, 0.4})
    for (double noise : {0.0, 0.01}) {
      SpecularProblem p = lobe({a}, 500, glm::dvec3(0.6, 0.5, 0.4), 0.15, noise, 1.0f, 6);
      const SpecularFit f = fit_specular(p);
      expect_sane(f);
      ASSERT_TRUE(f.has_specular) << a;
      EXPECT_FALSE(f.sigma_determined) << "alpha " << a << ": " << f.note;
      // K_s·lobe(α) matches the observed mean within the noise.
      const double model = f.ks.r * std::exp(-a * a / (2 * f.sigma * f.sigma));
      const double truth = 0.6 * std::exp(-a * a / (2 * 0.15 * 0.15));
      EXPECT_NEAR(model, truth, noise > 0 ? 3e-3 : 1e-5 * truth) << "alpha " << a;
    }
}

TEST(FittingStability, NoiseOnlySpecularDoesNotInventALobe) {
  // Half-normal noise (what I_s = max(I_max − I_min, 0) makes of pure
  // noise), σ_n = 0.01, on samples spread over 0..1 rad: the fit stays
  // finite, never fits worse than K_s = 0, and any lobe it reports is at
  // the noise level (mean of |N(0, σ_n)| ≈ 0.8 σ_n), not a real highlight.
  for (unsigned seed : {1u, 2u, 3u}) {
    SpecularProblem p = lobe(spread(500, 1.0), 5000, glm::dvec3(0.0), 0.1, 0.01, 1.0f, seed);
    const SpecularFit f = fit_specular(p);
    expect_sane(f);
    EXPECT_LE(specular_sse(p, f.ks, f.sigma), specular_sse(p, glm::dvec3(0.0), 0.1) * (1 + 1e-12));
    EXPECT_LT(std::max({f.ks.r, f.ks.g, f.ks.b}), 0.05) << "seed " << seed;
  }
}

TEST(FittingStability, ExtremeWeightsFromANearbyLightStayFinite) {
  // A light 1e-9 away with inverse-square falloff weighs 1e18; one 1e9 away
  // 1e-18. With observations in the usual range (so K_s = 0.5 / w), the fit
  // recovers K_s within 1e-4 relative and σ within 1e-4 relative from either.
  for (float w : {1e-18f, 1.0f, 1e18f}) {
    const glm::dvec3 ks = glm::dvec3(0.5, 0.4, 0.3) / double(w);
    SpecularProblem p = lobe(spread(40, 0.6), 400, ks, 0.12, 0.0, w, 8);
    const SpecularFit f = fit_specular(p);
    expect_sane(f);
    ASSERT_TRUE(f.has_specular) << w;
    EXPECT_NEAR(f.ks.r / ks.r, 1.0, 1e-4) << w;
    EXPECT_NEAR(f.sigma, 0.12, 1.2e-5) << w;
  }
}

TEST(FittingStability, ObservationGeometryWithLightAtZeroDistance) {
  // The encoder's shading inputs: a light exactly at the texel contributes
  // nothing (no direction); one just above the 1e-10 guard with
  // inverse-square falloff gives a huge but finite weight.
  const glm::vec3 p(0.1f, 0.2f, 0.3f), n(0, 0, 1), cam(0.1f, 0.2f, 3.3f);
  ObservationGeometry g;
  for (SpecularModel model : {SpecularModel::TorranceSparrowSimple, SpecularModel::TorranceSparrowFull}) {
    std::vector<LightSample> at{{p, glm::vec3(1.0f), true}};
    observation_geometry(p, n, cam, at, nullptr, model, 1.5f, g);
    EXPECT_EQ(g.diffuse_shading, glm::vec3(0.0f));
    EXPECT_TRUE(g.specular_terms.empty());
    // At the origin, where 1e-9 is representable next to the point.
    const glm::vec3 o(0.0f), cam_o(0.0f, 0.0f, 3.0f);
    std::vector<LightSample> near{{glm::vec3(0, 0, 1e-9f), glm::vec3(1.0f), true}};
    observation_geometry(o, n, cam_o, near, nullptr, model, 1.5f, g);
    EXPECT_TRUE(finite(g.diffuse_shading));
    EXPECT_GT(g.diffuse_shading.r, 1e17f);
    ASSERT_EQ(g.specular_terms.size(), 1u);
    EXPECT_TRUE(finite(g.specular_terms[0].weight));
    EXPECT_TRUE(std::isfinite(g.specular_terms[0].alpha));
    // Camera at the point: no view direction, nothing observed.
    observation_geometry(o, n, o, near, nullptr, model, 1.5f, g);
    EXPECT_FALSE(g.front_facing);
    EXPECT_TRUE(g.specular_terms.empty());
  }
}

}  // namespace
}  // namespace wtex::encoder
