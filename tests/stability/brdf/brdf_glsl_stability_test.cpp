// Stability suite, BRDF in GLSL (docs/stability.md): shaders/brdf.glsl on
// lavapipe, validation on, against common/brdf on every hard case. The GPU
// must produce no NaN/Inf, zero exactly where the CPU guards give zero, and
// agree with the CPU within the stated tolerance elsewhere.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "common/brdf/angles.h"
#include "common/brdf/conventions.h"
#include "tests/stability/brdf/brdf_cases.h"
#include "tests/stability/brdf/lavapipe_probe.h"

namespace wtex::stability {
namespace {

// GPU against CPU, both fp32 (docs/stability.md): 1e-7 K absolute, 2e-5
// relative, plus the lobe's conditioning: lavapipe's atan is good to ~5e-6
// of α (not correctly rounded), which moves ln(lobe) = −α²/2σ² by up to
// (α²/σ²)·5e-6, and the two half-vector computations differ by up to
// ~5e-7 rad, which moves it by (α/σ²)·5e-7.
double gpu_tolerance(double k, double cpu, double alpha, double sigma) {
  const double s = std::max(sigma, double(brdf::kMinGaussianSigma));
  return 1e-7 * k + std::fabs(cpu) * (2e-5 + alpha * alpha / (s * s) * 5e-6 + alpha / (s * s) * 5e-7);
}

TEST(BrdfGlslStability, AgreesWithCommonBrdfOnEveryHardCaseOnLavapipe) {
  const std::vector<BrdfCase> cases = stability_cases();
  auto run = run_probe_on_lavapipe(cases);
  ASSERT_TRUE(run.ok()) << run.error().message();
  std::printf("probe device: %s, %zu cases\n", run->device.c_str(), cases.size());
  double worst[3] = {0, 0, 0}, worst_angle = 0;
  size_t failures = 0, nonzero = 0;
  std::map<std::string, int> per_kind;  // at most 3 messages per (group, output)
  auto fail = [&](const BrdfCase& c, const char* what, double gpu, double cpu) {
    ++failures;
    if (++per_kind[c.group + " / " + what] <= 3)
      ADD_FAILURE() << c.group << " (mode " << c.mode << ", sigma " << c.sigma << ", N.L " << glm::dot(c.n, c.l)
                    << ", N.V " << glm::dot(c.n, c.v) << "): " << what << " GPU " << gpu << " CPU " << cpu;
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    const BrdfCase& c = cases[i];
    const BrdfOutputs& g = run->outputs[i];
    const BrdfOutputs cpu = evaluate_cpu(c);
    const float gv[3] = {g.lambert, g.simple, g.full}, cv[3] = {cpu.lambert, cpu.simple, cpu.full};
    const char* names[3] = {"lambert", "eq. 13", "eq. 9"};
    // α for the tolerance: the CPU angle between N and the half vector.
    const glm::vec3 n = cpu.n;
    const glm::vec3 l = c.mode == 1 ? brdf::direction_or_zero(c.p, c.l) : c.l;
    const glm::vec3 v = c.mode == 1 ? brdf::direction_or_zero(c.p, c.v) : c.v;
    glm::vec3 h(0.0f);
    const bool has_h = brdf::half_vector(l, v, h);
    const double alpha = has_h ? brdf::angle_between(n, h) : 0.0;
    for (int t = 0; t < 3; ++t) {
      if (!std::isfinite(gv[t])) {
        fail(c, names[t], gv[t], cv[t]);
        continue;
      }
      if (cv[t] != 0) ++nonzero;
      // Guards agree: a CPU zero is a GPU zero; a GPU zero is a CPU zero or
      // an fp32 underflow the CPU kept as a subnormal.
      if (cv[t] == 0.0f && gv[t] != 0.0f) fail(c, names[t], gv[t], cv[t]);
      if (gv[t] == 0.0f && !(cv[t] < 1e-30f)) fail(c, names[t], gv[t], cv[t]);
      const double tol = gpu_tolerance(c.k, cv[t], t == 0 ? 0.0 : alpha, c.sigma);
      const double err = std::fabs(double(gv[t]) - cv[t]);
      worst[t] = std::max(worst[t], err / tol);
      if (err > tol) fail(c, names[t], gv[t], cv[t]);
    }
    // angle_between(N, L): 1e-6 rad + 1e-5 relative (lavapipe's atan), and 0
    // exactly for a zero vector.
    if (!std::isfinite(g.angle) || std::fabs(g.angle - cpu.angle) > 1e-6 + 1e-5 * cpu.angle ||
        (cpu.angle == 0.0f) != (g.angle == 0.0f))
      fail(c, "angle_between", g.angle, cpu.angle);
    worst_angle = std::max(worst_angle, double(std::fabs(g.angle - cpu.angle)));
    // Shading inputs: the same N (unit or exactly zero) and the same |L|.
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(g.n[k]) || std::fabs(g.n[k] - cpu.n[k]) > 1e-6f) fail(c, "N component", g.n[k], cpu.n[k]);
    if ((cpu.n == glm::vec3(0.0f)) != (g.n == glm::vec3(0.0f))) fail(c, "zero N", glm::length(g.n), glm::length(cpu.n));
    if (!std::isfinite(g.l_length) || std::fabs(g.l_length - cpu.l_length) > 1e-6f) fail(c, "|L|", g.l_length, cpu.l_length);
  }
  for (const auto& [kind, n] : per_kind) std::printf("  %d failures: %s\n", n, kind.c_str());
  EXPECT_EQ(failures, 0u);
  EXPECT_GT(nonzero, cases.size() / 3);  // the lit half of the grid is not guarded out
  EXPECT_EQ(run->validation_faults, 0u);
  std::printf("GPU vs CPU worst error / tolerance: lambert %.3f, eq. 13 %.3f, eq. 9 %.3f; angle %.2e rad\n", worst[0],
              worst[1], worst[2], worst_angle);
}

}  // namespace
}  // namespace wtex::stability
