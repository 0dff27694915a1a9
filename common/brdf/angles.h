// Guarded angle helpers used by the BRDF terms.
#pragma once

#include <glm/vec3.hpp>

namespace wtex::brdf {

// sqrt of max(x, 0): rounding can make 1 - cos² slightly negative.
float safe_sqrt(float x);

// Angle in [0, π] between two unit vectors, computed as atan2(|a×b|, a·b):
// accurate near 0 and π, where acos(a·b) loses half the digits. 0 when a or
// b is the zero vector (GLSL leaves atan(0, 0) undefined; both sides agree).
float angle_between(const glm::vec3& a, const glm::vec3& b);

// Unit half vector H = (L+V)/|L+V| (eq. 12). Returns false (and leaves h
// untouched) when |L+V| < kDegenerateHalfLength, i.e. L ≈ −V.
bool half_vector(const glm::vec3& l, const glm::vec3& v, glm::vec3& h);

// Shading inputs (mirrored in shaders/brdf.glsl). v / |v|, or the zero vector
// when |v| <= min_length or v is not finite, so a zero-length interpolated
// normal or a light at the surface point contributes nothing instead of NaN.
// Scaled by the largest component first, so |v|² neither overflows (|v| up to
// FLT_MAX) nor goes subnormal (|v| down to min_length).
glm::vec3 normalize_or_zero(const glm::vec3& v, float min_length);

// Unit vector from `from` to `to`; zero when they are closer than
// kMinDirectionLength (conventions.h).
glm::vec3 direction_or_zero(const glm::vec3& from, const glm::vec3& to);

}  // namespace wtex::brdf
