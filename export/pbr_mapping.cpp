#include "export/pbr_mapping.h"

#include <algorithm>
#include <cmath>

namespace wtex::exporter {

// GGX (glTF) near its peak falls as (1 + t^2/alpha^2)^-2 ~ exp(-2 t^2/alpha^2);
// the Gaussian lobe as exp(-t^2 / 2 sigma^2). Equal curvature at the peak
// gives alpha = 2 sigma, and glTF's alpha is roughness^2.
// At the peak GGX reflects F0 D G / (4 cos cos) = F0 / (4 pi alpha^2) per unit
// irradiance. With glTF irradiance = pi x the paper's light intensity (the
// scale that makes baseColor = K_d exact for Lambert, whose glTF BRDF is
// baseColor / pi), the peak radiance is F0 / (4 alpha^2) = K_s when
// F0 = 4 alpha^2 K_s = 16 sigma^2 K_s.
PbrSpecular map_specular(const decode::Lobe& lobe) {
  PbrSpecular p;
  if (lobe.model == container::SpecularModel::None) return p;
  p.present = true;
  const float sigma = std::max(lobe.sigma, 0.0f);
  const float alpha = 2.0f * sigma;
  // sqrt of a value clamped to >= 0; roughness 1 is glTF's maximum.
  p.roughness = std::min(std::sqrt(alpha), 1.0f);
  const float a = p.roughness * p.roughness;  // the alpha glTF will use after the clamp
  p.specular_factor = 1.0f;
  for (int k = 0; k < 3; ++k) {
    float f0 = 4.0f * a * a * std::max(lobe.ks[k], 0.0f);
    if (f0 > 1.0f) {
      f0 = 1.0f;  // a reflectance cannot exceed 1
      p.clamped = true;
    }
    p.specular_color[k] = f0 / kGltfDielectricF0;  // 0.04 > 0: a constant
  }
  return p;
}

}  // namespace wtex::exporter
