// The container's Torrance-Sparrow lobe (I_s = K_s exp(-a^2 / 2 sigma^2),
// paper eq. 13, per light) as glTF metallic-roughness PBR with
// KHR_materials_specular. The derivation is in docs/export.md, "Specular".
#pragma once

#include <array>

#include "common/decode/decoded_parameters.h"

namespace wtex::exporter {

// glTF's default dielectric F0 (index of refraction 1.5).
inline constexpr float kGltfDielectricF0 = 0.04f;

struct PbrSpecular {
  bool present = false;                        // false: no lobe, specularFactor 0
  float roughness = 1.0f;                      // glTF roughnessFactor, [0, 1]
  float specular_factor = 0.0f;                // KHR_materials_specular specularFactor
  std::array<float, 3> specular_color{1, 1, 1};  // specularColorFactor, F0 / 0.04, F0 <= 1
  bool clamped = false;                        // some channel's F0 was above 1
};

PbrSpecular map_specular(const decode::Lobe& lobe);

}  // namespace wtex::exporter
