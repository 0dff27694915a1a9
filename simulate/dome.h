// Where the lamps of a dome rig stand (docs/scene.md, "rig": dome).
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "simulate/scene.h"

namespace wtex::sim {

// One position per (azimuth, zenith) pair, azimuth-major (zenith fastest, as
// the session's axes order them), in object coordinates at turntable angle 0,
// which is the lab frame the dome is fixed in. Azimuth 0 points from the
// centre towards the camera (or, for a camera on the pole, towards the image
// top); azimuths turn about the pole by the right-hand rule.
std::vector<glm::dvec3> dome_lamp_positions(const DomeSpec& dome, const LookAt& view);

}  // namespace wtex::sim
