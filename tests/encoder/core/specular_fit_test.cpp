#include "encoder/core/specular_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace wtex::encoder;

namespace {
SpecularProblem lobe_problem(glm::dvec3 ks, double sigma, int n, double alpha_max, double noise, unsigned seed) {
  SpecularProblem p;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ua(0.0, alpha_max);
  std::normal_distribution<double> un(0.0, noise);
  for (int i = 0; i < n; ++i) {
    const double a = ua(rng);
    SpecularTerm t{static_cast<float>(a), glm::vec3(1.0f)};
    SpecularSample s;
    s.first_term = static_cast<uint32_t>(p.terms.size());
    s.term_count = 1;
    const double e = std::exp(-a * a / (2 * sigma * sigma));
    for (int c = 0; c < 3; ++c) s.specular[c] = static_cast<float>(std::max(0.0, ks[c] * e + un(rng)));
    p.terms.push_back(t);
    p.samples.push_back(s);
  }
  return p;
}
}  // namespace

TEST(SpecularFit, RecoversKsAndSigmaFromNoiseFreeLobe) {
  auto p = lobe_problem({0.6, 0.5, 0.4}, 0.12, 4000, 0.6, 0.0, 1);
  SpecularFit f = fit_specular(p);
  ASSERT_TRUE(f.has_specular);
  EXPECT_TRUE(f.sigma_determined);
  EXPECT_NEAR(f.sigma, 0.12, 0.12 * 1e-3);
  EXPECT_NEAR(f.ks.r, 0.6, 0.6 * 1e-3);
  EXPECT_NEAR(f.ks.b, 0.4, 0.4 * 1e-3);
}

TEST(SpecularFit, StaysWithinFivePercentUnderNoise) {
  auto p = lobe_problem({0.6, 0.5, 0.4}, 0.2, 20000, 0.8, 0.01, 2);
  SpecularFit f = fit_specular(p);
  EXPECT_NEAR(f.sigma, 0.2, 0.01);
  EXPECT_NEAR(f.ks.g, 0.5, 0.025);
  EXPECT_LE(f.final_rms, f.initial_rms + 1e-12);
}

TEST(SpecularFit, NoSpecularLightReportsZeroInsteadOfDiverging) {
  auto p = lobe_problem({0.0, 0.0, 0.0}, 0.1, 1000, 0.5, 0.0, 3);
  SpecularFit f = fit_specular(p);
  EXPECT_FALSE(f.has_specular);
  EXPECT_EQ(f.ks, glm::dvec3(0.0));
  EXPECT_TRUE(std::isfinite(f.sigma));
}

TEST(SpecularFit, CollinearSamplesDoNotProduceNaN) {
  SpecularProblem p;
  for (int i = 0; i < 100; ++i) {
    p.terms.push_back({0.1f, glm::vec3(1.0f)});
    SpecularSample s;
    s.first_term = i;
    s.term_count = 1;
    s.specular = glm::vec3(0.3f);
    p.samples.push_back(s);
  }
  SpecularFit f = fit_specular(p);
  EXPECT_TRUE(std::isfinite(f.sigma));
  EXPECT_TRUE(std::isfinite(f.ks.r));
  // Whatever σ it settles on, the lobe reproduces the single observed value.
  EXPECT_NEAR(specular_sse(p, f.ks, f.sigma), 0.0, 1e-6);
}

TEST(SpecularFit, EmptyProblemIsHandled) {
  SpecularFit f = fit_specular(SpecularProblem{});
  EXPECT_FALSE(f.has_specular);
}
