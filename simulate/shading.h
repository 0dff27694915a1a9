// The scene's material evaluated at a surface point for one light, with the
// common/brdf functions. Terms are computed with unit reflectance and scaled
// per channel by the caller (albedo × light for diffuse, K_s × light for
// specular), so one call is one BRDF evaluation whatever the channel count.
#pragma once

#include <glm/glm.hpp>

#include "simulate/scene.h"
#include "simulate/surface.h"

namespace wtex::sim {

// Diffuse term with K_d = 1: Lambert (eq. 8) or Oren–Nayar.
float diffuse_term(const MaterialSpec& material, const glm::vec3& n, const glm::vec3& l, const glm::vec3& v);

// Specular term with K_s = 1 for the scene's model, times the point's ks
// scale (its ks map); roughness multiplied by the point's roughness scale. Must not be called for SpecularModel::None
// (the renderer skips the call entirely; this returns 0 there).
float specular_term(const MaterialSpec& material, const SurfacePoint& p, const glm::vec3& l, const glm::vec3& v);

}  // namespace wtex::sim
