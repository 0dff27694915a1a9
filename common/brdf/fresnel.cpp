#include "common/brdf/fresnel.h"

#include <algorithm>

#include "common/brdf/angles.h"

namespace wtex::brdf {

float fresnel_dielectric(float cos_vh, float eta) {
  // Clamp: V·H of unit vectors is in [0, 1] up to rounding.
  const float c = std::clamp(cos_vh, 0.0f, 1.0f);
  // η is floored just above 1: at η = 1 and c = 0 both g and c vanish and the
  // first ratio is 0/0. For η > 1, g >= sqrt(η² − 1) > 0.
  const float e = std::max(eta, 1.0001f);
  const float g = safe_sqrt(e * e - 1.0f + c * c);
  const float gm = g - c;
  const float gp = g + c;  // > 0, see above
  const float num = c * gp - 1.0f;
  const float den = c * gm + 1.0f;  // >= 1 because g >= c
  const float f = 0.5f * (gm * gm) / (gp * gp) * (1.0f + (num * num) / (den * den));
  return std::clamp(f, 0.0f, 1.0f);  // clamp: rounding only, F is in [0, 1]
}

}  // namespace wtex::brdf
