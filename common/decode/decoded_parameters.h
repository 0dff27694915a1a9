// The reflection parameters of a container as a decoder sees them (after the
// storage codec), in plain float arrays.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "common/container/diffuse_section.h"
#include "common/container/specular_section.h"
#include "common/core/result.h"

namespace wtex::decode {

struct AlbedoAtlas {
  uint32_t width = 0, height = 0;
  std::vector<float> rgb;  // (y·width + x)·3 + c
  float at(uint32_t x, uint32_t y, uint32_t c) const { return rgb[(static_cast<size_t>(y) * width + x) * 3 + c]; }
};

// Unsupported for codecs this build cannot decode; Coded albedo goes
// through albedo_codec.h.
Result<AlbedoAtlas> decode_albedo(const container::DiffuseParams& diffuse);

struct Lobe {
  container::SpecularModel model = container::SpecularModel::None;
  std::array<float, 3> ks{};
  float sigma = 0;
  float fresnel_ior = 0;
};
Lobe decode_lobe(const container::SpecularParams& specular);

}  // namespace wtex::decode
