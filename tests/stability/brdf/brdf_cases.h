// The hard BRDF cases of the stability suite (docs/stability.md, "BRDF"),
// shared by the CPU test and the lavapipe test so both see the same inputs.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace wtex::stability {

// One probe case. mode 0: l and v are directions, passed to the terms as
// they are. mode 1: the shading-input path of shade.frag: n is an
// interpolated normal (any length), l and v are the light and camera
// positions and p the surface point.
struct BrdfCase {
  glm::vec3 n{0, 0, 1}, l{0, 0, 1}, v{0, 0, 1};
  float k = 0.7f, sigma = 0.2f, eta = 1.5f;
  glm::vec3 p{0.0f};
  int mode = 0;
  std::string group;  // which hard case it belongs to (for messages)
};

// What one case evaluates to: the terms with K = case.k, the angle between
// the N and L actually used, the N used and |L| used (0 or 1).
struct BrdfOutputs {
  float lambert = 0, simple = 0, full = 0, angle = 0;
  glm::vec3 n{0.0f};
  float l_length = 0;
};

// Dense hemisphere grid (zenith 0..180° in 7.5° steps, exactly 90° built
// with z = 0) for L against a coarser grid for V, at σ = 1e-6, 0.2 and 10,
// plus every named hard case.
std::vector<BrdfCase> stability_cases();

// common/brdf on one case, exactly as the probe shader runs it.
BrdfOutputs evaluate_cpu(const BrdfCase& c);

// Independent double-precision evaluation of the simplified (eq. 13) and
// full (eq. 9) terms from the same float inputs, with the same guards. The
// accuracy tests compare common/brdf's fp32 result with these.
struct DoubleReference {
  double simple = 0, full = 0;
  double alpha = 0;    // angle N–H, radians (0 where the lobe is guarded out)
  double n_dot_v = 0, n_dot_l = 0;
};
DoubleReference evaluate_double(const glm::vec3& n, const glm::vec3& l, const glm::vec3& v, double k, double sigma,
                                double eta);

// Unit vector at zenith theta (from +z) and azimuth phi, computed in double.
glm::vec3 direction(double theta, double phi);
// A unit vector whose z component (its cosine to N = +z) is exactly c.
glm::vec3 direction_with_cosine(float c, double phi);

}  // namespace wtex::stability
