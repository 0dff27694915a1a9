#include "common/brdf/ward.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "common/brdf/angles.h"
#include "common/brdf/conventions.h"

namespace wtex::brdf {

float ward_anisotropic(const glm::vec3& n, const glm::vec3& x, const glm::vec3& y, const glm::vec3& l,
                       const glm::vec3& v, float k_s, float alpha_x, float alpha_y) {
  const float cos_i = glm::dot(n, l);
  const float cos_r = glm::dot(n, v);
  // Grazing (<= kMinCosine) counts as unlit / unseen: conventions.h.
  if (!(cos_i > kMinCosine) || !(cos_r > kMinCosine)) return 0.0f;
  glm::vec3 h;
  if (!half_vector(l, v, h)) return 0.0f;
  const float h_dot_n = glm::dot(h, n);
  // Division guard: with N·L > 0 and N·V > 0, H·N > 0 except for rounding.
  if (!(h_dot_n > 0.0f)) return 0.0f;
  // Floor the roughness (conventions.h): keeps 1/(αx αy) finite.
  const float ax = std::max(alpha_x, kMinWardAlpha);
  const float ay = std::max(alpha_y, kMinWardAlpha);
  const float hx = glm::dot(h, x) / ax;
  const float hy = glm::dot(h, y) / ay;
  const float exponent = -(hx * hx + hy * hy) / (h_dot_n * h_dot_n);
  // √cos_i · √cos_r, not √(cos_i cos_r): the product of two grazing cosines
  // (1e-30 each) underflows to 0 in fp32 and the division would give Inf.
  // Each root is >= 1e-15 since both cosines exceed kMinCosine (checked above).
  const float norm = 4.0f * std::numbers::pi_v<float> * ax * ay * (std::sqrt(cos_i) * std::sqrt(cos_r));
  return k_s * cos_i * std::exp(exponent) / norm;
}

}  // namespace wtex::brdf
