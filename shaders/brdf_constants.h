// The guard constants of the BRDF terms, written once for the C++ BRDF
// (namespace wtex::brdf; common/brdf/conventions.h includes this file) and the GLSL mirror (shaders/brdf.glsl, through
// GL_GOOGLE_include_directive), so the CPU reference and the shaders test
// the same thresholds. Plain `float` literals with an f suffix read the same
// in both languages.
#ifndef WTEX_BRDF_CONSTANTS_H
#define WTEX_BRDF_CONSTANTS_H

#ifdef __cplusplus
namespace wtex::brdf {
#define WTEX_BRDF_CONSTANT inline constexpr float
#else
#define WTEX_BRDF_CONSTANT const float
#endif

// |L + V| below this means L and V are (nearly) opposite and H = (L+V)/|L+V|
// is dominated by rounding: the terms that need H return 0 there.
WTEX_BRDF_CONSTANT kDegenerateHalfLength = 1e-6f;

// Roughness floor (radians) for the Gaussian lobe exp(-α²/2σ²): with σ = 0 and
// α = 0 the exponent would be 0/0. 1e-4 rad keeps 2σ² = 2e-8, a normal fp32
// number, and is already narrower than any camera pixel's footprint.
WTEX_BRDF_CONSTANT kMinGaussianSigma = 1e-4f;

// Shading inputs (angles.h normalize_or_zero / direction_or_zero): a vector
// shorter than this has no direction and becomes the zero vector, so every
// term then returns 0 (its N·L or N·V is 0). Directions between points (a
// light or the camera at the surface point) use 1e-10 object units; an
// interpolated normal that cancelled on a crease uses 1e-20. Both are far
// above the fp32 subnormal range (~1.2e-38), where a GPU that flushes
// denormals to zero and the CPU would disagree.
WTEX_BRDF_CONSTANT kMinDirectionLength = 1e-10f;
WTEX_BRDF_CONSTANT kMinNormalLength = 1e-20f;

// Cosines (N·L, N·V) at or below this count as grazing: the terms return 0.
// Subnormal cosines lose precision (eq. 9 came out 9% low at N·V = 1e-44),
// overflow Oren–Nayar's tan β = sin/cos (NaN), and a GPU that flushes
// denormals would return 0 where the CPU keeps eq. 9's O(1) F·G/cos θ_r.
// 1e-30 is 23 orders below what rounding of unit vectors resolves (~6e-8),
// so nothing measurable is lost.
WTEX_BRDF_CONSTANT kMinCosine = 1e-30f;

#undef WTEX_BRDF_CONSTANT
#ifdef __cplusplus
}  // namespace wtex::brdf
#endif

#endif
