// Anisotropic Ward term: G. J. Ward, "Measuring and Modeling Anisotropic
// Reflection", SIGGRAPH 1992, eq. 5, written with the half vector so that no
// trigonometry is needed (tan²δ cos²φ = (H·X)²/(H·N)², and the same for Y):
//
//   I_s = K_s cos θ_i / (4π αx αy sqrt(cos θ_i cos θ_r))
//         · exp(−((H·X/αx)² + (H·Y/αy)²) / (H·N)²)
//
// This is Ward's BRDF times cos θ_i, i.e. the intensity seen under a point
// light with K_s = ρ_s × light (conventions.h). X and Y are the unit tangent
// and bitangent of the surface: αx is the roughness along X, αy along Y.
#pragma once

#include <glm/vec3.hpp>

namespace wtex::brdf {

// Returns 0 for N·L <= 0, N·V <= 0 or L ≈ −V. αx, αy are floored at
// kMinWardAlpha (conventions.h).
float ward_anisotropic(const glm::vec3& n, const glm::vec3& x, const glm::vec3& y, const glm::vec3& l,
                       const glm::vec3& v, float k_s, float alpha_x, float alpha_y);

}  // namespace wtex::brdf
