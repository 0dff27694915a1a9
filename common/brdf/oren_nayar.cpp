#include "common/brdf/oren_nayar.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "common/brdf/angles.h"
#include "common/brdf/conventions.h"

namespace wtex::brdf {

float oren_nayar(const glm::vec3& n, const glm::vec3& l, const glm::vec3& v, float k_d, float sigma) {
  const float cos_i = glm::dot(n, l);
  const float cos_r = glm::dot(n, v);
  // Grazing (<= kMinCosine) counts as unlit / unseen: conventions.h. It also
  // bounds tan β <= 1/kMinCosine = 1e30, so B·tan β never reaches Inf (or 0·Inf).
  if (!(cos_i > kMinCosine) || !(cos_r > kMinCosine)) return 0.0f;

  const float s2 = sigma * sigma;
  // Both denominators are >= 0.09 > 0 for any σ.
  const float a = 1.0f - 0.5f * s2 / (s2 + 0.33f);
  const float b = 0.45f * s2 / (s2 + 0.09f);

  // cos(φ_i − φ_r) from the projections of L and V onto the tangent plane.
  const glm::vec3 l_t = l - n * cos_i;
  const glm::vec3 v_t = v - n * cos_r;
  const float len_prod = glm::length(l_t) * glm::length(v_t);
  // Division guard: when L or V is along N the azimuth is undefined, but then
  // β = 0 and tan β = 0, so the whole B term vanishes anyway.
  const float cos_phi = len_prod > 1e-12f ? glm::dot(l_t, v_t) / len_prod : 0.0f;

  // α is the larger angle, so sin α uses the smaller cosine; β the smaller
  // angle, so tan β uses the larger cosine (> 0 here, checked above).
  const float cos_alpha = std::min(cos_i, cos_r);
  const float cos_beta = std::max(cos_i, cos_r);
  const float sin_alpha = safe_sqrt(1.0f - cos_alpha * cos_alpha);
  const float tan_beta = safe_sqrt(1.0f - cos_beta * cos_beta) / cos_beta;

  return k_d * cos_i * (a + b * std::max(0.0f, cos_phi) * sin_alpha * tan_beta);
}

}  // namespace wtex::brdf
