// Oren–Nayar rough diffuse term: the *qualitative* model of Oren & Nayar,
// "Generalization of Lambert's Reflectance Model", SIGGRAPH 1994 (the
// simplified form without the interreflection term):
//
//   I = K_d cos θ_i (A + B · max(0, cos(φ_i − φ_r)) · sin α · tan β)
//   A = 1 − 0.5 σ²/(σ² + 0.33),  B = 0.45 σ²/(σ² + 0.09)
//   α = max(θ_i, θ_r),  β = min(θ_i, θ_r)
//
// σ is the standard deviation of the facet slope angle in radians. σ = 0 gives
// A = 1, B = 0, i.e. exactly Lambert (eq. 8). K_d includes the light.
#pragma once

#include <glm/vec3.hpp>

namespace wtex::brdf {

// Returns 0 for N·L <= 0 or N·V <= 0. Negative σ is treated as 0 (only σ² is
// used, but a negative roughness is a caller error the scene parser rejects).
float oren_nayar(const glm::vec3& n, const glm::vec3& l, const glm::vec3& v, float k_d, float sigma);

}  // namespace wtex::brdf
