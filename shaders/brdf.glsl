// GLSL mirror of common/brdf (angles.cpp, torrance_sparrow.cpp, lambert.cpp,
// fresnel.cpp, geometric_attenuation.cpp): same guards, same constants, so
// the runtime and the CPU reference agree (tests/runtime checks it).
#ifndef WTEX_BRDF_GLSL
#define WTEX_BRDF_GLSL

// kDegenerateHalfLength, kMinGaussianSigma, kMinCosine, kMinDirectionLength
// and kMinNormalLength: the constants of common/brdf, from the header both
// languages include.
#include "brdf_constants.h"
// Largest finite float: rejects infinite inputs in normalize_or_zero.
const float kFloatMax = 3.40282347e38;

// Angle between unit vectors via atan2(|a×b|, a·b): accurate near 0 and π,
// where acos(a·b) loses half its digits. GLSL leaves atan(0, 0) undefined, so
// a zero vector returns 0 explicitly (as angles.cpp does).
//
// The atan2 is written out for accuracy: a driver's built-in atan may be
// less accurate than the 1e-6 rad tests/stability/brdf allows (llvmpipe's
// is, on its hard cases), while this polynomial is the same on every device
// (bench_draw_variants times the two).
// With s = |a×b| >= 0 the angle is atan(q) or π/2 − atan(q) for
// q = min(s, |c|) / max(s, |c|) in [0, 1], reflected to π − angle when c < 0.
// atan(q) = q P(q²), P of degree 7 fitted to atan(q)/q on Chebyshev nodes
// of [0, 1] (weighted least squares): at most 1.4e-7 rad from atan in
// float32, about one ulp of π/2 (tests/stability/brdf allows 1e-6 rad).
float atan_unit(float q) {  // q in [0, 1]
  float q2 = q * q;
  return q * (0.99999922513961792 +
              q2 * (-0.33329537510871887 +
                    q2 * (0.19943080842494965 +
                          q2 * (-0.13892041146755219 +
                                q2 * (0.09601656347513199 +
                                      q2 * (-0.05538170039653778 +
                                            q2 * (0.021509254351258278 + q2 * -0.0039602573961019516)))))));
}
float angle_between(vec3 a, vec3 b) {
  float s = length(cross(a, b)), c = dot(a, b);
  float ac = abs(c);
  float hi = max(s, ac), lo = min(s, ac);
  if (hi == 0.0) return 0.0;  // s = c = 0: a zero vector
  float t = atan_unit(lo / hi);  // hi > 0 checked above
  if (s > ac) t = 1.5707963267948966 - t;
  if (c < 0.0) t = 3.1415926535897932 - t;
  return t;
}

// angles.cpp normalize_or_zero: v/|v|, or zero when |v| <= min_length or v is
// not finite. Scaled by the largest component so |v|² neither overflows nor
// goes subnormal (a GPU may flush subnormals to 0, the CPU does not).
vec3 normalize_or_zero(vec3 v, float min_length) {
  vec3 a = abs(v);
  float m = max(a.x, max(a.y, a.z));
  // |v| < 2m, so m <= min_length/2 means too short; the negation catches NaN.
  if (!(m > 0.5 * min_length) || !(m <= kFloatMax)) return vec3(0.0);
  vec3 u = v / m;            // m > 0 checked above
  float len_u = length(u);   // in [1, √3]
  if (!(m * len_u > min_length)) return vec3(0.0);
  return u / len_u;          // len_u >= 1
}

// angles.cpp direction_or_zero: unit vector from `from` to `to`, zero when
// they (nearly) coincide.
vec3 direction_or_zero(vec3 from, vec3 to) { return normalize_or_zero(to - from, kMinDirectionLength); }

// Unit half vector (eq. 12); false when L ≈ −V (no meaningful bisector).
bool half_vector(vec3 l, vec3 v, out vec3 h) {
  vec3 s = l + v;
  float len = length(s);
  h = vec3(0.0);
  if (!(len >= kDegenerateHalfLength)) return false;
  h = s / len;  // len >= 1e-6 checked above
  return true;
}

// Gaussian facet lobe exp(−α²/2σ²); σ floored (see above); a large exponent
// underflows to 0, never NaN.
float gaussian_lobe(float alpha, float sigma) {
  float s = max(sigma, kMinGaussianSigma);
  return exp(-(alpha * alpha) / (2.0 * s * s));
}

// Eq. 8: K_d (N·L), zero when the light or the camera is behind the surface.
float lambert(vec3 n, vec3 l, vec3 v, float kd) {
  float nl = dot(n, l), nv = dot(n, v);
  if (!(nl > kMinCosine) || !(nv > kMinCosine)) return 0.0;  // grazing counts as unlit / unseen
  return kd * nl;
}

// Eq. 13: K_s exp(−α²/2σ²), α via atan2 (the lobe peak is where acos is worst).
float torrance_sparrow_simple(vec3 n, vec3 l, vec3 v, float ks, float sigma) {
  if (!(dot(n, l) > kMinCosine) || !(dot(n, v) > kMinCosine)) return 0.0;  // grazing: unlit / unseen
  vec3 h;
  if (!half_vector(l, v, h)) return 0.0;
  return ks * gaussian_lobe(angle_between(n, h), sigma);
}

float safe_sqrt(float x) { return sqrt(max(x, 0.0)); }  // 1 − cos² can round below 0

// Exact dielectric Fresnel (Cook & Torrance 1982), as common/brdf/fresnel.cpp.
float fresnel_dielectric(float cos_vh, float eta) {
  float c = clamp(cos_vh, 0.0, 1.0);  // rounding only
  float e = max(eta, 1.0001);         // η = 1, c = 0 would make the first ratio 0/0
  float g = safe_sqrt(e * e - 1.0 + c * c);
  float gm = g - c;
  float gp = g + c;  // > 0 since g >= sqrt(η² − 1) > 0
  float num = c * gp - 1.0;
  float den = c * gm + 1.0;  // >= 1 because g >= c
  float f = 0.5 * (gm * gm) / (gp * gp) * (1.0 + (num * num) / (den * den));
  return clamp(f, 0.0, 1.0);
}

// V-groove attenuation G = min(1, 2(N·H)(N·V)/(V·H), 2(N·H)(N·L)/(V·H)).
float geometric_attenuation(float nh, float nv, float nl, float vh) {
  if (!(vh > 0.0)) return 0.0;  // division guard: V·H <= 0 only through rounding
  float masking = 2.0 * nh * nv / vh;
  float shadowing = 2.0 * nh * nl / vh;
  return clamp(min(masking, shadowing), 0.0, 1.0);
}

// Eq. 9: F G K_s / cos θ_r · exp(−α²/2σ²).
float torrance_sparrow_full(vec3 n, vec3 l, vec3 v, float ks, float sigma, float eta) {
  float nl = dot(n, l), nv = dot(n, v);
  // Grazing counts as unlit / unseen; without the floor a GPU that flushes a
  // subnormal N·V to 0 would drop an O(1) F·G/N·V that the CPU keeps.
  if (!(nl > kMinCosine) || !(nv > kMinCosine)) return 0.0;
  vec3 h;
  if (!half_vector(l, v, h)) return 0.0;
  float g = geometric_attenuation(dot(n, h), nv, nl, dot(v, h));
  if (g == 0.0) return 0.0;  // keeps 0·∞ out where the lobe and 1/cos θ_r meet
  float f = fresnel_dielectric(dot(v, h), eta);
  // Division by N·V > 0 (checked above); G bounds the ratio at grazing view.
  return f * g * ks / nv * gaussian_lobe(angle_between(n, h), sigma);
}

#endif
