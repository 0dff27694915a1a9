// Global specular lobe shared by every surface point (paper §2.1, eq. 13):
//   I_s,c = K_s,c · Σ_lights I_l,c · f_l · exp(−α_l² / 2σ²)
// with one σ for the object and K_s per channel. f_l = 1 for the simplified
// model (eq. 13) and F·G / cos θ_r for the full model (eq. 9); the caller
// computes it, because it does not depend on σ.
//
// Initialisation: log-linear regression of ln(I_s / I_l f) on α² over the
// samples inside the lobe (one light dominant), then Levenberg–Marquardt on
// (K_s,r, K_s,g, K_s,b, σ) over all samples.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace wtex::encoder {

// One specular sample for one light (multi-light samples list several terms
// with the same `sample` id).
struct SpecularTerm {
  float alpha = 0;            // angle between N and H, radians, >= 0
  glm::vec3 weight{0.0f};     // I_l,c · f_l
};

struct SpecularSample {
  glm::vec3 specular{0.0f};  // separated I_s
  uint32_t first_term = 0;   // range in SpecularProblem::terms
  uint32_t term_count = 0;
};

struct SpecularProblem {
  std::vector<SpecularSample> samples;
  std::vector<SpecularTerm> terms;
};

struct SpecularFitOptions {
  int max_iterations = 50;
  // σ is searched in [sigma_min, sigma_max] (radians). The lower bound keeps
  // α²/2σ² finite; the upper bound is beyond any glossy lobe (a Gaussian of
  // 1.5 rad is flat over the hemisphere and indistinguishable from diffuse).
  double sigma_min = 1e-3;
  double sigma_max = 1.5;
  // σ used when the data cannot determine it (no specular light, or every
  // sample at one angle).
  double sigma_default = 0.1;
  // Samples whose luminance is below this fraction of the brightest (robust
  // maximum) sample are not used by the log-linear initialisation.
  double init_threshold = 0.05;
};

struct SpecularFit {
  glm::dvec3 ks{0.0};
  double sigma = 0.1;
  bool has_specular = false;  // false: no specular signal; ks == 0
  bool sigma_determined = false;  // false: σ left at the default
  int iterations = 0;
  double initial_rms = 0, final_rms = 0;
  size_t samples = 0;
  std::string note;  // why the fit stopped or fell back, for the log
};

SpecularFit fit_specular(const SpecularProblem& problem, const SpecularFitOptions& options = {});

// Sum of squared residuals of a candidate lobe (for tests and reports).
double specular_sse(const SpecularProblem& problem, const glm::dvec3& ks, double sigma);

}  // namespace wtex::encoder
