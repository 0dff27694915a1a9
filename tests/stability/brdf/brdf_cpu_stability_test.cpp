// Stability suite, BRDF on the CPU (docs/stability.md): common/brdf never
// returns NaN, Inf or a negative value on the hard cases, returns exactly 0
// where its guards apply, and stays within a stated tolerance of an
// independent double-precision evaluation everywhere else.
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "common/brdf/angles.h"
#include "common/brdf/conventions.h"
#include "common/brdf/oren_nayar.h"
#include "common/brdf/torrance_sparrow.h"
#include "common/brdf/ward.h"
#include "tests/stability/brdf/brdf_cases.h"

namespace wtex::stability {
namespace {

constexpr double kPi = std::numbers::pi;

bool guarded_out(const BrdfCase& c, const BrdfOutputs& o) {
  // What conventions.h promises a 0 for, evaluated on the vectors used.
  glm::vec3 n = c.n, l = c.l, v = c.v;
  if (c.mode == 1) {
    n = o.n;
    l = brdf::direction_or_zero(c.p, c.l);
    v = brdf::direction_or_zero(c.p, c.v);
  }
  return !(glm::dot(n, l) > brdf::kMinCosine) || !(glm::dot(n, v) > brdf::kMinCosine) ||
         !(glm::length(l + v) >= brdf::kDegenerateHalfLength);
}

TEST(BrdfStability, EveryHardCaseIsFiniteAndNonNegative) {
  const auto cases = stability_cases();
  ASSERT_GT(cases.size(), 30000u);
  size_t bad = 0;
  for (const BrdfCase& c : cases) {
    const BrdfOutputs o = evaluate_cpu(c);
    for (float x : {o.lambert, o.simple, o.full, o.angle, o.n.x, o.n.y, o.n.z, o.l_length})
      if (!std::isfinite(x)) ++bad;
    if (o.lambert < 0 || o.simple < 0 || o.full < 0 || o.angle < 0 || o.angle > float(kPi) + 1e-6f) ++bad;
    if (bad && bad < 5) ADD_FAILURE() << c.group << ": non-finite or negative output";
  }
  EXPECT_EQ(bad, 0u);
}

TEST(BrdfStability, GrazingBackFacingAndOppositeDirectionsGiveExactlyZero) {
  size_t guarded = 0, lit = 0;
  for (const BrdfCase& c : stability_cases()) {
    const BrdfOutputs o = evaluate_cpu(c);
    if (guarded_out(c, o)) {
      ++guarded;
      EXPECT_EQ(o.simple, 0.0f) << c.group;
      EXPECT_EQ(o.full, 0.0f) << c.group;
      const glm::vec3 n = c.mode == 1 ? o.n : c.n;
      const glm::vec3 l = c.mode == 1 ? brdf::direction_or_zero(c.p, c.l) : c.l;
      const glm::vec3 v = c.mode == 1 ? brdf::direction_or_zero(c.p, c.v) : c.v;
      if (!(glm::dot(n, l) > brdf::kMinCosine) || !(glm::dot(n, v) > brdf::kMinCosine)) {
        EXPECT_EQ(o.lambert, 0.0f) << c.group;
      }
    } else if (c.k > 0) {
      ++lit;
      EXPECT_GT(o.lambert, 0.0f) << c.group;  // a lit, seen point is never black
    }
  }
  EXPECT_GT(guarded, 1000u);  // the suite does reach the guards
  EXPECT_GT(lit, 5000u);
}

// Tolerance of a float term against the double evaluation of the same float
// inputs (docs/stability.md): 1e-7 K absolute, 1e-6 relative (~8 fp32
// ulps), plus the lobe's own conditioning: d ln(lobe)/dα = α/σ², times an
// angle error of 1e-7 rad (the fp32 half vector's rounding).
double term_tolerance(double k, double ref, double alpha, double sigma) {
  const double s = std::max(sigma, double(brdf::kMinGaussianSigma));
  return 1e-7 * k + ref * (1e-6 + alpha / (s * s) * 1e-7);
}

TEST(BrdfStability, Fp32TermsStayWithinToleranceOfDoublePrecision) {
  double worst_simple = 0, worst_full = 0;
  size_t compared = 0;
  for (const BrdfCase& c : stability_cases()) {
    if (c.mode != 0) continue;
    const BrdfOutputs o = evaluate_cpu(c);
    const DoubleReference r = evaluate_double(c.n, c.l, c.v, c.k, c.sigma, c.eta);
    const double ts = term_tolerance(c.k, r.simple, r.alpha, c.sigma);
    const double tf = term_tolerance(c.k, r.full, r.alpha, c.sigma);
    const double es = std::fabs(o.simple - r.simple), ef = std::fabs(o.full - r.full);
    worst_simple = std::max(worst_simple, es / ts);
    worst_full = std::max(worst_full, ef / tf);
    EXPECT_LE(es, ts) << c.group << " simple: fp32 " << o.simple << " double " << r.simple << " sigma " << c.sigma;
    EXPECT_LE(ef, tf) << c.group << " full: fp32 " << o.full << " double " << r.full << " sigma " << c.sigma;
    ++compared;
  }
  std::printf("fp32 vs double over %zu cases: worst error / tolerance %.3f (eq. 13), %.3f (eq. 9)\n", compared,
              worst_simple, worst_full);
}

TEST(BrdfStability, AngleNearZeroAndPiKeepsItsDigits) {
  // N·H → 1: atan2(|a×b|, a·b) in fp32 keeps the angle to ~1e-7 rad
  // absolute (the cross product's rounding), from α = 1e-7 up to π − 1e-5,
  // where acos(a·b) in fp32 is off by up to ~3.5e-4 rad (acos' slope is
  // infinite at 1: a·b = 1 − α²/2 rounds to 1 for α < 2.4e-4). The
  // reference is the double angle of the same float vectors.
  double worst = 0, acos_worst = 0;
  for (double a : {1e-7, 1e-6, 1e-5, 1e-4, 2e-4, 1e-3, 0.1, 1.0, 2.0, 3.0, kPi - 1e-3, kPi - 1e-5}) {
    for (double phi : {0.0, 0.7, 2.1}) {
      for (bool axis : {true, false}) {
        // N = +z exactly (the grid's normal) and a general tilted N.
        const double t0 = axis ? 0.0 : 0.3;
        const glm::vec3 n = direction(t0, phi), b = direction(t0 + a, phi);
        const glm::dvec3 nd(n), bd(b);
        const double ref = std::atan2(glm::length(glm::cross(nd, bd)), glm::dot(nd, bd));
        const double err = std::fabs(double(brdf::angle_between(n, b)) - ref);
        worst = std::max(worst, err);
        EXPECT_LE(err, 2e-7) << "alpha " << a << (axis ? " from +z" : " tilted");
        const double naive = std::acos(std::clamp(glm::dot(n, b), -1.0f, 1.0f));
        acos_worst = std::max(acos_worst, std::fabs(naive - ref));
      }
    }
  }
  // The case is sharp: the naive fp32 acos fails it by three orders of magnitude.
  EXPECT_GT(acos_worst, 1e-4);
  std::printf("angle_between worst error %.2e rad (fp32 acos(dot): %.2e rad)\n", worst, acos_worst);
}

TEST(BrdfStability, RoughnessIsFlooredBelowAndSaturatesAbove) {
  const glm::vec3 n(0, 0, 1), l = direction(0.5, 0.0), v = direction(0.5 + 1e-4, kPi);
  const float at_floor = brdf::torrance_sparrow_simple(n, l, v, 1.0f, brdf::kMinGaussianSigma);
  for (float s : {-1.0f, 0.0f, 1e-30f, 1e-6f, 5e-5f}) {
    EXPECT_EQ(brdf::torrance_sparrow_simple(n, l, v, 1.0f, s), at_floor) << s;
    EXPECT_TRUE(std::isfinite(brdf::torrance_sparrow_full(n, l, v, 1.0f, s, 1.5f))) << s;
  }
  // σ = 10 and beyond: the lobe is flat, exp(−α²/2σ²) >= exp(−π²/200) over
  // the whole sphere; σ² overflowing fp32 (σ = 1e30) still gives 1, not NaN.
  for (float s : {10.0f, 1e3f, 1e20f, 1e30f, std::numeric_limits<float>::max()})
    for (double a : {0.0, 0.5, 1.5, 3.0}) {
      const float lobe = brdf::gaussian_lobe(float(a), s);
      EXPECT_GE(lobe, std::exp(-kPi * kPi / 200) - 1e-6) << s;
      EXPECT_LE(lobe, 1.0f) << s;
    }
}

TEST(BrdfStability, ZeroSpecularReflectanceIsExactlyZeroEverywhere) {
  for (const BrdfCase& c : stability_cases()) {
    BrdfCase z = c;
    z.k = 0.0f;
    const BrdfOutputs o = evaluate_cpu(z);
    ASSERT_EQ(o.simple, 0.0f) << c.group;
    ASSERT_EQ(o.full, 0.0f) << c.group;
    ASSERT_EQ(o.lambert, 0.0f) << c.group;
  }
}

TEST(BrdfStability, ShadingInputsAtZeroDistanceOrZeroLengthHaveNoDirection) {
  const glm::vec3 p(0.3f, -0.2f, 0.5f);
  EXPECT_EQ(brdf::direction_or_zero(p, p), glm::vec3(0.0f));
  EXPECT_EQ(brdf::direction_or_zero(p, p + glm::vec3(0, 0, 1e-12f)), glm::vec3(0.0f));
  EXPECT_NEAR(glm::length(brdf::direction_or_zero(glm::vec3(0.0f), glm::vec3(0, 0, 1e-9f))), 1.0f, 1e-6f);
  // Far away: |d|² would overflow fp32; the scaled form still normalises.
  const glm::vec3 far = brdf::direction_or_zero(glm::vec3(0.0f), glm::vec3(0, 1e30f, 1e30f));
  EXPECT_NEAR(far.y, std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(far.z, std::sqrt(0.5f), 1e-6f);
  const glm::vec3 dir(0.0f, 0.6f, 0.8f);
  for (float len : {1e-19f, 1e-15f, 1e-6f, 1.0f, 1e20f, 1e38f}) {
    const glm::vec3 u = brdf::normalize_or_zero(dir * len, brdf::kMinNormalLength);
    EXPECT_NEAR(u.y, 0.6f, 1e-6f) << len;
    EXPECT_NEAR(u.z, 0.8f, 1e-6f) << len;
  }
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  for (glm::vec3 bad : {glm::vec3(0.0f), dir * 1e-21f, dir * 1e-38f, glm::vec3(1e-45f, 0, 0), glm::vec3(inf, 0, 1),
                        glm::vec3(nan, 0, 1), glm::vec3(0, nan, 0)})
    EXPECT_EQ(brdf::normalize_or_zero(bad, brdf::kMinNormalLength), glm::vec3(0.0f));
  // A zero normal or a light at the point makes every term exactly 0.
  const glm::vec3 l = direction(0.3, 0.0), v = direction(0.3, kPi);
  EXPECT_EQ(brdf::torrance_sparrow_full(glm::vec3(0.0f), l, v, 1.0f, 0.2f, 1.5f), 0.0f);
  EXPECT_EQ(brdf::torrance_sparrow_simple(glm::vec3(0, 0, 1), glm::vec3(0.0f), v, 1.0f, 0.2f), 0.0f);
  EXPECT_EQ(brdf::angle_between(glm::vec3(0.0f), l), 0.0f);
}

TEST(BrdfStability, OrenNayarAndWardStayFiniteOnTheHardCases) {
  // These two have no GLSL mirror (the runtime shades Lambert + Torrance–
  // Sparrow), so they are checked on the CPU only.
  const glm::vec3 x(1, 0, 0), y(0, 1, 0);
  size_t bad = 0;
  for (const BrdfCase& c : stability_cases()) {
    if (c.mode != 0 || c.n != glm::vec3(0, 0, 1)) continue;
    for (float s : {0.0f, 1e-6f, 0.3f, 10.0f}) {
      const float on = brdf::oren_nayar(c.n, c.l, c.v, c.k, s);
      const float w = brdf::ward_anisotropic(c.n, x, y, c.l, c.v, c.k, s, 2 * s);
      if (!std::isfinite(on) || on < 0 || !std::isfinite(w) || w < 0) ++bad;
    }
  }
  EXPECT_EQ(bad, 0u);
}

}  // namespace
}  // namespace wtex::stability
