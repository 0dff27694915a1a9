#include "common/brdf/angles.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "common/brdf/conventions.h"

namespace wtex::brdf {

float safe_sqrt(float x) {
  // Clamp: 1 - cos² computed in fp32 can come out as -1e-8 for cos ≈ 1.
  return std::sqrt(std::max(x, 0.0f));
}

float angle_between(const glm::vec3& a, const glm::vec3& b) {
  // atan2 is defined for (0, 0) (returns 0), so even a zero vector is safe.
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

bool half_vector(const glm::vec3& l, const glm::vec3& v, glm::vec3& h) {
  const glm::vec3 sum = l + v;
  const float len = glm::length(sum);
  // Division guard: L ≈ −V has no meaningful bisector.
  if (!(len >= kDegenerateHalfLength)) return false;
  h = sum / len;
  return true;
}

}  // namespace wtex::brdf
