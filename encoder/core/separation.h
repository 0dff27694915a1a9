// Diffuse/specular separation from linear-polarizer images (paper A.2).
//
// Diffuse reflection is unpolarized, so every polarizer angle passes half of
// it; specular reflection keeps the light's polarization, so it follows
// Malus's law:  I(θ) = I_d/2 + I_s cos²(θ − φ).
//  - Two angles 90° apart (eqs. 6–7): I_min = I_d/2, I_max = I_d/2 + I_s, so
//    I_d = 2 I_min and I_s = max(I_max − I_min, 0).
//  - Three or more angles: least squares fit of I(θ) = a + b cos 2θ + c sin 2θ;
//    the amplitude √(b² + c²) = I_s/2 and a = (I_d + I_s)/2 give
//    I_s = 2√(b² + c²), I_d = 2(a − √(b² + c²)). This uses every image and
//    does not need an angle at the exact maximum (paper §2.1).
#pragma once

#include <array>
#include <vector>

#include "common/core/result.h"

namespace wtex::encoder {

struct Separated {
  float diffuse = 0;   // I_d
  float specular = 0;  // I_s
};

class PolarizerSeparator {
 public:
  // InvalidArgument for fewer than two angles, two angles not 90° apart, or
  // three or more that do not determine the cos 2θ / sin 2θ fit (e.g. all
  // equal modulo 180°).
  static Result<PolarizerSeparator> make(const std::vector<double>& angles_deg);

  size_t angle_count() const { return angles_.size(); }
  // values[k] is the intensity seen through angles_deg[k].
  Separated separate(const float* values) const;

 private:
  std::vector<double> angles_;
  // Rows of the least-squares pseudo-inverse (a, b, c) for >= 3 angles.
  std::array<std::vector<double>, 3> pinv_;
};

}  // namespace wtex::encoder
