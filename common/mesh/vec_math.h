// Small guarded vector helpers on GLM types shared by mesh and rendering code.
#pragma once

#include <cmath>

#include <glm/glm.hpp>

namespace wtex {

// Normalise v, or return `fallback` when |v| is zero/denormal/non-finite
// (dividing by such a length would give Inf/NaN).
inline glm::vec3 safe_normalize(const glm::vec3& v, const glm::vec3& fallback = glm::vec3(0, 0, 1)) {
  const float len2 = glm::dot(v, v);
  // 1e-30 keeps 1/sqrt(len2) far from overflow; the isfinite test rejects
  // NaN/Inf components that would otherwise propagate.
  if (!(len2 > 1e-30f) || !std::isfinite(len2)) return fallback;
  return v / std::sqrt(len2);
}

inline glm::dvec3 safe_normalize(const glm::dvec3& v,
                                 const glm::dvec3& fallback = glm::dvec3(0, 0, 1)) {
  const double len2 = glm::dot(v, v);
  // Same guard as the float version with a double-sized floor.
  if (!(len2 > 1e-200) || !std::isfinite(len2)) return fallback;
  return v / std::sqrt(len2);
}

// Clamp to [-1, 1] before acos: rounding can push a dot product of unit
// vectors slightly outside, where acos returns NaN.
inline float safe_acos(float x) { return std::acos(glm::clamp(x, -1.0f, 1.0f)); }
inline double safe_acos(double x) { return std::acos(glm::clamp(x, -1.0, 1.0)); }

// sqrt of max(x, 0): rounding can make a mathematically non-negative
// quantity (1 - cos^2) slightly negative.
inline float safe_sqrt(float x) { return std::sqrt(glm::max(x, 0.0f)); }
inline double safe_sqrt(double x) { return std::sqrt(glm::max(x, 0.0)); }

inline bool all_finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace wtex
