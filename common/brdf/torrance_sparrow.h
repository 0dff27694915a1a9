// Torrance–Sparrow specular terms (Torrance & Sparrow, "Theory for
// Off-Specular Reflection from Roughened Surfaces", JOSA 1967) in the paper's
// notation (appendix A.2). α is the angle between N and H (eqs. 11–12), σ the
// surface roughness in radians, K_s includes the light.
#pragma once

#include <glm/vec3.hpp>

namespace wtex::brdf {

// The Gaussian facet lobe exp(−α²/2σ²) for an angle α >= 0. σ is floored at
// kMinGaussianSigma (see conventions.h). Large exponents underflow to exactly 0.
float gaussian_lobe(float alpha, float sigma);

// Paper eq. 13, the simplified model used by the paper's renderer:
//   I_s = K_s exp(−α²/2σ²)
// Returns 0 for N·L <= 0, N·V <= 0 or L ≈ −V.
float torrance_sparrow_simple(const glm::vec3& n, const glm::vec3& l, const glm::vec3& v, float k_s,
                              float sigma);

// Paper eq. 9, the full model:
//   I_s = F G K_s / cos θ_r · exp(−α²/2σ²)
// F: exact dielectric Fresnel (fresnel.h) at V·H with relative index eta.
// G: Torrance–Sparrow V-groove attenuation (geometric_attenuation.h).
// G <= 2(N·H)(N·V)/(V·H) keeps G/cos θ_r bounded at grazing view.
// Returns 0 for N·L <= 0, N·V <= 0 or L ≈ −V.
float torrance_sparrow_full(const glm::vec3& n, const glm::vec3& l, const glm::vec3& v, float k_s, float sigma,
                            float eta);

}  // namespace wtex::brdf
