// Radiometric conventions shared by every BRDF function in common/brdf/.
//
// The functions return the *observed intensity* of one reflection term for one
// point light, in the paper's convention (appendix A.2): the reflectances K_d
// and K_s already include the light source, so
//
//     pixel value = sum over lights of  term(N, L, V, K, params)
//
// with no separate 1/distance² factor. A scene's light intensity I_light
// multiplies K_d and K_s before the call (K = reflectance × I_light). Eq. 8
// then reads I_d = K_d · cos θ_i: a Lambert surface with K_d = 1 lit head-on
// gives exactly 1.
//
// Vector conventions: N, L, V are unit vectors pointing *away* from the
// surface point (L towards the light, V towards the camera). Callers normalise;
// the functions never rely on |N| = 1 beyond rounding.
//
// Every function returns exactly 0 when N·L <= kMinCosine (light behind the
// surface, or grazing), when N·V <= kMinCosine (surface seen from behind or
// edge-on) and, for terms that use the half vector, when L ≈ −V (half vector
// undefined). docs/stability.md lists the cases and their tests.
#pragma once

// kDegenerateHalfLength, kMinGaussianSigma, kMinDirectionLength,
// kMinNormalLength and kMinCosine: written once for C++ and the shaders.
#include "shaders/brdf_constants.h"

namespace wtex::brdf {

// Ward roughness floor: 1/(4π αx αy) stays below ~8e4 (finite in fp32 and in
// the fp16 range used for storage) and (H·X/αx)² never forms 0·∞ at H = N.
inline constexpr float kMinWardAlpha = 1e-3f;

}  // namespace wtex::brdf
