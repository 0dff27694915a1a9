// Guarded angle helpers used by the BRDF terms.
#pragma once

#include <glm/vec3.hpp>

namespace wtex::brdf {

// sqrt of max(x, 0): rounding can make 1 - cos² slightly negative.
float safe_sqrt(float x);

// Angle in [0, π] between two unit vectors, computed as atan2(|a×b|, a·b):
// accurate near 0 and π, where acos(a·b) loses half the digits.
float angle_between(const glm::vec3& a, const glm::vec3& b);

// Unit half vector H = (L+V)/|L+V| (eq. 12). Returns false (and leaves h
// untouched) when |L+V| < kDegenerateHalfLength, i.e. L ≈ −V.
bool half_vector(const glm::vec3& l, const glm::vec3& v, glm::vec3& h);

}  // namespace wtex::brdf
