#include "simulate/dome.h"

#include <cmath>
#include <numbers>

namespace wtex::sim {
namespace {

// The dome's azimuth-0 direction: perpendicular to the pole, towards the eye.
// A camera (almost) on the pole has no such direction; then the viewing
// direction's or else the view's up's part perpendicular to the pole serves
// (the parser refuses an up parallel to the viewing direction, so one of the
// two is not parallel to the pole).
glm::dvec3 azimuth_reference(const DomeSpec& dome, const LookAt& view) {
  for (const glm::dvec3& v : {view.eye - dome.centre, view.target - view.eye, view.up}) {
    const glm::dvec3 flat = v - dome.pole * glm::dot(v, dome.pole);
    if (glm::length(flat) > 1e-6 * glm::length(v)) return glm::normalize(flat);  // length > 0: safe
  }
  return glm::dvec3(1, 0, 0);  // unreachable (see above)
}

double radians(double deg) { return deg * std::numbers::pi / 180.0; }

}  // namespace

std::vector<glm::dvec3> dome_lamp_positions(const DomeSpec& dome, const LookAt& view) {
  const glm::dvec3 e1 = azimuth_reference(dome, view);
  const glm::dvec3 e2 = glm::cross(dome.pole, e1);  // pole and e1 are orthonormal: e2 is a unit vector
  std::vector<glm::dvec3> out;
  out.reserve(dome.azimuth.values.size() * dome.zenith.values.size());
  for (double az : dome.azimuth.values)
    for (double zen : dome.zenith.values) {
      const double a = radians(az), z = radians(zen);
      const glm::dvec3 dir = std::sin(z) * (std::cos(a) * e1 + std::sin(a) * e2) + std::cos(z) * dome.pole;
      out.push_back(dome.centre + dome.radius * dir);
    }
  return out;
}

}  // namespace wtex::sim
