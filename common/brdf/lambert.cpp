#include "common/brdf/lambert.h"

#include <glm/geometric.hpp>

#include "common/brdf/conventions.h"

namespace wtex::brdf {

float lambert(const glm::vec3& n, const glm::vec3& l, const glm::vec3& v, float k_d) {
  const float n_dot_l = glm::dot(n, l);
  const float n_dot_v = glm::dot(n, v);
  // Grazing (<= kMinCosine) counts as unlit / unseen: conventions.h.
  if (!(n_dot_l > kMinCosine) || !(n_dot_v > kMinCosine)) return 0.0f;
  return k_d * n_dot_l;
}

}  // namespace wtex::brdf
