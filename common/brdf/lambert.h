// Lambertian diffuse term, paper eq. 8: I_d = K_d (N·L) = K_d cos θ_i.
#pragma once

#include <glm/vec3.hpp>

namespace wtex::brdf {

// K_d includes the light (see conventions.h). Returns 0 for N·L <= 0 and for
// N·V <= 0 (a back-facing surface is not seen, whatever the light does).
float lambert(const glm::vec3& n, const glm::vec3& l, const glm::vec3& v, float k_d);

}  // namespace wtex::brdf
