#include "common/brdf/torrance_sparrow.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "common/brdf/angles.h"
#include "common/brdf/conventions.h"
#include "common/brdf/fresnel.h"
#include "common/brdf/geometric_attenuation.h"

namespace wtex::brdf {

float gaussian_lobe(float alpha, float sigma) {
  // Floor σ so 2σ² is never 0 (α = 0 would give 0/0); see conventions.h.
  const float s = std::max(sigma, kMinGaussianSigma);
  // exp of a large negative argument underflows to +0, never NaN.
  return std::exp(-(alpha * alpha) / (2.0f * s * s));
}

float torrance_sparrow_simple(const glm::vec3& n, const glm::vec3& l, const glm::vec3& v, float k_s,
                              float sigma) {
  // Grazing (<= kMinCosine) counts as unlit / unseen: conventions.h.
  if (!(glm::dot(n, l) > kMinCosine) || !(glm::dot(n, v) > kMinCosine)) return 0.0f;
  glm::vec3 h;
  if (!half_vector(l, v, h)) return 0.0f;
  // α via atan2, not acos(N·H): the lobe peak (α → 0) is where acos is worst.
  return k_s * gaussian_lobe(angle_between(n, h), sigma);
}

float torrance_sparrow_full(const glm::vec3& n, const glm::vec3& l, const glm::vec3& v, float k_s, float sigma,
                            float eta) {
  const float n_dot_l = glm::dot(n, l);
  const float n_dot_v = glm::dot(n, v);
  // Grazing (<= kMinCosine) counts as unlit / unseen: conventions.h. A GPU
  // that flushes a subnormal N·V to 0 would otherwise drop an O(1) F·G/N·V.
  if (!(n_dot_l > kMinCosine) || !(n_dot_v > kMinCosine)) return 0.0f;
  glm::vec3 h;
  if (!half_vector(l, v, h)) return 0.0f;
  const float n_dot_h = glm::dot(n, h);
  const float v_dot_h = glm::dot(v, h);
  const float g = geometric_attenuation(n_dot_h, n_dot_v, n_dot_l, v_dot_h);
  if (g == 0.0f) return 0.0f;  // also keeps 0·∞ out when lobe and 1/cos θ_r meet
  const float f = fresnel_dielectric(v_dot_h, eta);
  // Division by cos θ_r = N·V > 0 (checked above); G <= 2(N·H)(N·V)/(V·H)
  // bounds the ratio, so it stays finite at grazing view.
  return f * g * k_s / n_dot_v * gaussian_lobe(angle_between(n, h), sigma);
}

}  // namespace wtex::brdf
