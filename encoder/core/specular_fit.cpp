#include "encoder/core/specular_fit.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <glm/geometric.hpp>

namespace wtex::encoder {

namespace {

double luminance(const glm::dvec3& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

// Σ_l w_l exp(−α_l²/2σ²) and its derivative with respect to σ, per channel.
struct LobeSum {
  glm::dvec3 value{0.0};
  glm::dvec3 dsigma{0.0};
};

LobeSum lobe_sum(const SpecularProblem& p, const SpecularSample& s, double sigma) {
  LobeSum r;
  // sigma >= sigma_min > 0 is enforced by the callers, so 1/σ² is finite.
  const double inv2s2 = 1.0 / (2.0 * sigma * sigma);
  for (uint32_t k = 0; k < s.term_count; ++k) {
    const SpecularTerm& t = p.terms[s.first_term + k];
    const double a2 = static_cast<double>(t.alpha) * t.alpha;
    const double e = std::exp(-a2 * inv2s2);  // underflows to 0 for far-off lobes: fine
    const glm::dvec3 w(t.weight);
    r.value += w * e;
    // d/dσ exp(−α²/2σ²) = exp(...) · α²/σ³
    r.dsigma += w * (e * a2 / (sigma * sigma * sigma));
  }
  return r;
}

}  // namespace

double specular_sse(const SpecularProblem& problem, const glm::dvec3& ks, double sigma) {
  double sse = 0;
  for (const SpecularSample& s : problem.samples) {
    const LobeSum l = lobe_sum(problem, s, sigma);
    const glm::dvec3 r = ks * l.value - glm::dvec3(s.specular);
    sse += glm::dot(r, r);
  }
  return sse;
}

namespace {

// The 99.5th percentile of the samples' luminance: a scale of the signal
// that a few hot pixels do not move.
double robust_luminance_max(const std::vector<double>& lum) {
  std::vector<double> sorted = lum;
  const size_t q = std::min(sorted.size() - 1, static_cast<size_t>(0.995 * static_cast<double>(sorted.size())));
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(q), sorted.end());
  return sorted[q];
}

// Where Levenberg–Marquardt starts.
struct LobeStart {
  glm::dvec3 ks{0.0};
  double sigma = 0;
  bool sigma_known = false;
  std::string note;
};

// Log-linear initialisation on single-term samples inside the lobe:
// ln(I_s,c / w_c) = ln K_s,c − α² / 2σ², one slope shared by the channels.
// Too few such samples: the default lobe, scaled to the data's mean.
LobeStart initial_lobe(const SpecularProblem& problem, const std::vector<double>& lum, double robust_max,
                       const SpecularFitOptions& o) {
  double sx = 0, sxx = 0, n = 0;
  glm::dvec3 sy(0.0), sxy(0.0);
  for (size_t i = 0; i < problem.samples.size(); ++i) {
    const SpecularSample& s = problem.samples[i];
    if (s.term_count != 1 || lum[i] < o.init_threshold * robust_max) continue;
    const SpecularTerm& t = problem.terms[s.first_term];
    bool ok = true;
    glm::dvec3 y(0.0);
    for (int c = 0; c < 3; ++c) {
      // Both must be positive for the logarithm; skip the sample otherwise.
      if (!(s.specular[c] > 0.0f) || !(t.weight[c] > 0.0f)) ok = false;
      else y[c] = std::log(static_cast<double>(s.specular[c]) / t.weight[c]);
    }
    if (!ok) continue;
    const double x = static_cast<double>(t.alpha) * t.alpha;
    sx += x;
    sxx += x * x;
    sy += y;
    sxy += x * y;
    n += 1;
  }
  LobeStart start;
  start.sigma = o.sigma_default;
  if (n >= 2) {
    const double var = sxx - sx * sx / n;  // n >= 2
    if (var > 1e-12 * std::max(1.0, sxx)) {
      // Slope of the regression averaged over channels (weighted equally).
      const glm::dvec3 cov = sxy - sx * sy / n;
      const double slope = (cov.r + cov.g + cov.b) / (3.0 * var);  // var > 0 checked
      if (slope < 0) {
        start.sigma = std::sqrt(-1.0 / (2.0 * slope));  // slope < 0, so the root is real
        start.sigma = std::clamp(start.sigma, o.sigma_min, o.sigma_max);
        start.sigma_known = true;
      }
      for (int c = 0; c < 3; ++c) start.ks[c] = std::exp((sy[c] - slope * sx) / n);
    } else {
      // Every sample at the same α (collinear design): the slope is unknown.
      for (int c = 0; c < 3; ++c) start.ks[c] = std::exp(sy[c] / n);
      start.note = "all lobe samples at one angle: sigma not determined by the log-linear fit";
    }
    return start;
  }
  double num = 0, den = 0;
  for (const SpecularSample& s : problem.samples) {
    const LobeSum l = lobe_sum(problem, s, start.sigma);
    num += luminance(glm::dvec3(s.specular));
    den += luminance(l.value);
  }
  start.ks = glm::dvec3(den > 0 ? num / den : 0.0);  // den = 0: no light reaches any sample
  return start;
}

// JᵀJ and Jᵀr of the residuals K_s,c · lobe_c − I_s,c over θ = (K_r, K_g, K_b, σ).
void normal_equations(const SpecularProblem& problem, const glm::dvec3& ks, double sigma, Eigen::Matrix4d& jtj,
                      Eigen::Vector4d& jtr) {
  jtj = Eigen::Matrix4d::Zero();
  jtr = Eigen::Vector4d::Zero();
  for (const SpecularSample& s : problem.samples) {
    const LobeSum l = lobe_sum(problem, s, sigma);
    for (int c = 0; c < 3; ++c) {
      const double r = ks[c] * l.value[c] - s.specular[c];
      Eigen::Vector4d j = Eigen::Vector4d::Zero();
      j(c) = l.value[c];
      j(3) = ks[c] * l.dsigma[c];
      jtj += j * j.transpose();
      jtr += j * r;
    }
  }
}

// Levenberg–Marquardt on θ = (K_r, K_g, K_b, σ) from (ks, sigma), in place.
// Returns the iterations taken; `sse` is the final sum of squared residuals.
int levenberg_marquardt(const SpecularProblem& problem, const SpecularFitOptions& o, glm::dvec3& ks, double& sigma,
                        double& sse) {
  double lambda = 1e-3;
  sse = specular_sse(problem, ks, sigma);
  int it = 0;
  for (; it < o.max_iterations; ++it) {
    Eigen::Matrix4d jtj;
    Eigen::Vector4d jtr;
    normal_equations(problem, ks, sigma, jtj, jtr);
    bool improved = false;
    for (int tries = 0; tries < 10 && !improved; ++tries) {
      Eigen::Matrix4d a = jtj;
      for (int d = 0; d < 4; ++d) a(d, d) += lambda * std::max(jtj(d, d), 1e-12);
      const Eigen::Vector4d step = a.ldlt().solve(-jtr);
      if (!step.allFinite()) {
        lambda *= 10;
        continue;
      }
      glm::dvec3 ks_new = ks;
      for (int c = 0; c < 3; ++c) ks_new[c] = std::max(0.0, ks[c] + step(c));  // K_s >= 0
      const double sigma_new = std::clamp(sigma + step(3), o.sigma_min, o.sigma_max);
      const double sse_new = specular_sse(problem, ks_new, sigma_new);
      if (sse_new < sse) {
        const double rel = (sse - sse_new) / std::max(sse, 1e-300);
        ks = ks_new;
        sigma = sigma_new;
        sse = sse_new;
        lambda = std::max(lambda * 0.3, 1e-9);
        improved = true;
        if (rel < 1e-10) it = o.max_iterations;  // converged
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  return std::min(it, o.max_iterations);
}

}  // namespace

SpecularFit fit_specular(const SpecularProblem& problem, const SpecularFitOptions& o) {
  SpecularFit fit;
  fit.sigma = o.sigma_default;
  fit.samples = problem.samples.size();
  if (problem.samples.empty()) {
    fit.note = "no specular samples";
    return fit;
  }
  std::vector<double> lum(problem.samples.size());
  for (size_t i = 0; i < lum.size(); ++i) lum[i] = luminance(glm::dvec3(problem.samples[i].specular));
  const double robust_max = robust_luminance_max(lum);
  const double count = static_cast<double>(problem.samples.size());  // > 0: checked above
  if (!(robust_max > 1e-6)) {
    // No specular light at all: report K_s = 0 rather than fit noise.
    fit.note = "no specular signal (99.5th percentile of I_s is ~0)";
    fit.initial_rms = fit.final_rms = std::sqrt(specular_sse(problem, fit.ks, fit.sigma) / count);
    return fit;
  }
  LobeStart start = initial_lobe(problem, lum, robust_max, o);
  fit.note = start.note;
  fit.initial_rms = std::sqrt(specular_sse(problem, start.ks, start.sigma) / count);
  double sse = 0;
  fit.iterations = levenberg_marquardt(problem, o, start.ks, start.sigma, sse);
  fit.ks = start.ks;
  fit.sigma = start.sigma;
  fit.final_rms = std::sqrt(sse / count);
  fit.has_specular = luminance(fit.ks) > 0;
  // σ is meaningful when the lobe has signal and the data span several angles.
  fit.sigma_determined = fit.has_specular && (start.sigma_known || fit.note.empty());
  if (!fit.has_specular) {
    fit.ks = glm::dvec3(0.0);
    if (fit.note.empty()) fit.note = "fit converged to K_s = 0";
  }
  return fit;
}

}  // namespace wtex::encoder
