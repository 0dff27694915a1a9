// Fresnel reflectance of a dielectric for unpolarised light: the exact form
// (average of the s and p reflectances) as written by Cook & Torrance, "A
// Reflectance Model for Computer Graphics", ACM TOG 1982, eq. for F:
//
//   F = ½ (g−c)²/(g+c)² · (1 + (c(g+c) − 1)² / (c(g−c) + 1)²)
//   c = V·H,  g² = η² − 1 + c²
#pragma once

namespace wtex::brdf {

// cos_vh = V·H in [0, 1]; eta = relative index of refraction, > 1 (the scene
// parser enforces 1 < η <= 4). Returns a value in [0, 1].
float fresnel_dielectric(float cos_vh, float eta);

}  // namespace wtex::brdf
