#include "common/brdf/angles.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "common/brdf/conventions.h"

namespace wtex::brdf {

float safe_sqrt(float x) {
  // Clamp: 1 - cos² computed in fp32 can come out as -1e-8 for cos ≈ 1.
  return std::sqrt(std::max(x, 0.0f));
}

float angle_between(const glm::vec3& a, const glm::vec3& b) {
  const float s = glm::length(glm::cross(a, b)), c = glm::dot(a, b);
  // atan2(0, 0) is 0 in C but undefined in GLSL: return the 0 explicitly so
  // shaders/brdf.glsl can do the same (a zero vector has no angle).
  if (s == 0.0f && c == 0.0f) return 0.0f;
  return std::atan2(s, c);
}

bool half_vector(const glm::vec3& l, const glm::vec3& v, glm::vec3& h) {
  const glm::vec3 sum = l + v;
  const float len = glm::length(sum);
  // Division guard: L ≈ −V has no meaningful bisector.
  if (!(len >= kDegenerateHalfLength)) return false;
  h = sum / len;
  return true;
}

glm::vec3 normalize_or_zero(const glm::vec3& v, float min_length) {
  const float m = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  // |v| <= √3·m < 2m: m <= min_length/2 already means |v| <= min_length. The
  // negated test also catches NaN; m <= FLT_MAX rejects infinities.
  if (!(m > 0.5f * min_length) || !(m <= std::numeric_limits<float>::max())) return glm::vec3(0.0f);
  const glm::vec3 u = v / m;             // m > 0 checked above; max |u_i| = 1
  const float len_u = glm::length(u);    // in [1, √3]: no overflow, no underflow
  if (!(m * len_u > min_length)) return glm::vec3(0.0f);  // too short to have a direction
  return u / len_u;                      // len_u >= 1
}

glm::vec3 direction_or_zero(const glm::vec3& from, const glm::vec3& to) {
  return normalize_or_zero(to - from, kMinDirectionLength);
}

}  // namespace wtex::brdf
