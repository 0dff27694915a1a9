#include "common/image/srgb.h"

#include <algorithm>
#include <cmath>

namespace wtex {

// IEC 61966-2-1 constants: linear segment below 0.04045 (encoded) /
// 0.0031308 (linear), power 2.4 segment above.
float srgb_to_linear(float encoded) {
  const double e = std::clamp(static_cast<double>(encoded), 0.0, 1.0);
  if (e <= 0.04045) return static_cast<float>(e / 12.92);
  return static_cast<float>(std::pow((e + 0.055) / 1.055, 2.4));
}

float linear_to_srgb(float linear) {
  const double l = std::clamp(static_cast<double>(linear), 0.0, 1.0);
  if (l <= 0.0031308) return static_cast<float>(l * 12.92);
  // l > 0.0031308 here, so pow of a positive base is well defined.
  return static_cast<float>(1.055 * std::pow(l, 1.0 / 2.4) - 0.055);
}

}  // namespace wtex
