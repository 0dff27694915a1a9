// The reflection model summed over point lights at one surface point (eq. 2
// of the paper without the 1/L normalisation; common/brdf/conventions.h):
// K_d·max(N·L, 0) plus the container's specular lobe per light and channel.
// Written once for the C++ side; shaders/shade.frag runs the same loop per
// fragment, and the runtime's CPU≡GPU tests hold the two together.
#pragma once

#include <span>

#include <glm/vec3.hpp>

#include "common/decode/decoded_parameters.h"

namespace wtex::decode {

// A light that is on, in object space.
struct ShadingLight {
  glm::vec3 position{0.0f};
  glm::vec3 intensity{0.0f};  // per channel
};

struct PointReflection {
  glm::vec3 diffuse{0.0f};   // Lambert over the lights
  glm::vec3 specular{0.0f};  // the lobe over the lights (0 without one)
};

// n: the unit surface normal (or zero: no reflection), v: the unit
// direction to the camera. Zero when the camera sees the back of the
// surface (N·V <= 0), as the fragment shader does.
PointReflection reflect_point_lights(const glm::vec3& position, const glm::vec3& n, const glm::vec3& v,
                                     const glm::vec3& kd, const Lobe& lobe, std::span<const ShadingLight> lights);

}  // namespace wtex::decode
