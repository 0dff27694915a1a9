// Procedural patterns over texture space, used for albedo and roughness maps.
// Each returns a weight in [0, 1] at texture coordinate (u, v); the pattern
// repeats `scale` times per unit of u and v.
#pragma once

#include "simulate/scene.h"

namespace wtex::sim {

// constant: 0 everywhere; checker: 0/1 squares; stripes: 0/1 bands along u;
// heart: 1 inside a heart curve (x²+y²−1)³ − x²y³ <= 0 centred in each tile;
// noise: smooth value noise (cubic-interpolated lattice hash).
float pattern_weight(Pattern pattern, float scale, float u, float v);

// Material inputs at a surface point that come from texture space.
struct TexelInputs {
  glm::vec3 albedo;         // linear reflectance in [0, 1] per channel
  float roughness_scale;    // multiplies σ (Torrance–Sparrow) or αx, αy (Ward)
};

}  // namespace wtex::sim
