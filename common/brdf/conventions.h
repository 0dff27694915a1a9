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

namespace wtex::brdf {

// |L + V| below this means L and V are (nearly) opposite and H = (L+V)/|L+V|
// is dominated by rounding: the terms that need H return 0 there.
inline constexpr float kDegenerateHalfLength = 1e-6f;

// Roughness floor (radians) for the Gaussian lobe exp(-α²/2σ²): with σ = 0 and
// α = 0 the exponent would be 0/0. 1e-4 rad keeps 2σ² = 2e-8, a normal fp32
// number, and is already narrower than any camera pixel's footprint.
inline constexpr float kMinGaussianSigma = 1e-4f;

// Ward roughness floor: 1/(4π αx αy) stays below ~8e4 (finite in fp32 and in
// the fp16 range used for storage) and (H·X/αx)² never forms 0·∞ at H = N.
inline constexpr float kMinWardAlpha = 1e-3f;

// Shading inputs (angles.h normalize_or_zero / direction_or_zero): a vector
// shorter than this has no direction and becomes the zero vector, so every
// term then returns 0 (its N·L or N·V is 0). Directions between points (a
// light or the camera at the surface point) use 1e-10 object units; an
// interpolated normal that cancelled on a crease uses 1e-20. Both are far
// above the fp32 subnormal range (~1.2e-38), where a GPU that flushes
// denormals to zero and the CPU would disagree.
inline constexpr float kMinDirectionLength = 1e-10f;
inline constexpr float kMinNormalLength = 1e-20f;

// Cosines (N·L, N·V) at or below this count as grazing: the terms return 0.
// Subnormal cosines lose precision (eq. 9 came out 9% low at N·V = 1e-44),
// overflow Oren–Nayar's tan β = sin/cos (NaN), and a GPU that flushes
// denormals would return 0 where the CPU keeps eq. 9's O(1) F·G/cos θ_r.
// 1e-30 is 23 orders below what rounding of unit vectors resolves (~6e-8),
// so nothing measurable is lost.
inline constexpr float kMinCosine = 1e-30f;

}  // namespace wtex::brdf
