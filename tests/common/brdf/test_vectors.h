// Small helpers shared by the BRDF tests: directions from spherical angles.
#pragma once

#include <cmath>

#include <glm/vec3.hpp>

namespace wtex::brdf::test {

inline constexpr float kPi = 3.14159265358979f;

inline float deg(float d) { return d * kPi / 180.0f; }

// Unit vector with zenith θ from +z and azimuth φ from +x (radians).
inline glm::vec3 spherical(float theta, float phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

inline const glm::vec3 kN{0.0f, 0.0f, 1.0f};
inline const glm::vec3 kX{1.0f, 0.0f, 0.0f};
inline const glm::vec3 kY{0.0f, 1.0f, 0.0f};

}  // namespace wtex::brdf::test
