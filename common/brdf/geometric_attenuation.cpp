#include "common/brdf/geometric_attenuation.h"

#include <algorithm>

namespace wtex::brdf {

float geometric_attenuation(float n_dot_h, float n_dot_v, float n_dot_l, float v_dot_h) {
  // Division guard: V·H is cos of at most 90° for a valid half vector.
  if (!(v_dot_h > 0.0f)) return 0.0f;
  const float masking = 2.0f * n_dot_h * n_dot_v / v_dot_h;
  const float shadowing = 2.0f * n_dot_h * n_dot_l / v_dot_h;
  // Clamp below at 0: negative cosines mean the point is not visible/lit.
  return std::clamp(std::min(masking, shadowing), 0.0f, 1.0f);
}

}  // namespace wtex::brdf
