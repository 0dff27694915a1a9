// The sRGB transfer function (IEC 61966-2-1), exact piecewise form, both
// directions. Inputs outside [0, 1] are clamped: PNG codes cannot encode them.
#pragma once

namespace wtex {

// Encoded sRGB value in [0,1] -> linear in [0,1] (the EOTF).
float srgb_to_linear(float encoded);
// Linear -> encoded sRGB in [0,1] (the inverse EOTF).
float linear_to_srgb(float linear);

}  // namespace wtex
