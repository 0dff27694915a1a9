// Geometric attenuation (masking/shadowing by V-grooves) of Torrance & Sparrow
// 1967 in the closed form given by Blinn 1977 and Cook & Torrance 1982:
//
//   G = min(1, 2(N·H)(N·V)/(V·H), 2(N·H)(N·L)/(V·H))
#pragma once

namespace wtex::brdf {

// All cosines of unit vectors; returns a value in [0, 1]. V·H <= 0 (only
// possible through rounding for a valid half vector) returns 0.
float geometric_attenuation(float n_dot_h, float n_dot_v, float n_dot_l, float v_dot_h);

}  // namespace wtex::brdf
