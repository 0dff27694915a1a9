// The specular parameters section: one reflection lobe shared by all surface
// points, as in the paper (docs/container.md, "specular").
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/core/result.h"

namespace wtex::container {

enum class SpecularModel : uint32_t {
  None = 0,                       // diffuse only
  SimplifiedTorranceSparrow = 1,  // eq. 13: K_s exp(-alpha^2 / 2 sigma^2)
  TorranceSparrow = 2,            // eq. 9: F G K_s / cos(theta_r) exp(-alpha^2 / 2 sigma^2)
};
const char* specular_model_name(SpecularModel model);

enum class SpecularCodec : uint32_t {
  Float32 = 0,  // K_s as float32 per channel, sigma float32
  Paper = 1,    // K_s as 1 byte per channel times ks_scale, sigma float32 (paper §3.3)
};
const char* specular_codec_name(SpecularCodec codec);

struct SpecularParams {
  SpecularModel model = SpecularModel::None;
  SpecularCodec codec = SpecularCodec::Float32;
  uint32_t channels = 3;
  std::array<float, 4> ks{};              // Float32 codec; unused channels 0
  std::array<uint8_t, 4> ks_quantized{};  // Paper codec
  float ks_scale = 0.f;                   // Paper codec: K_s = byte * ks_scale
  float sigma = 0.f;                      // radians, > 0 unless model is None
  float fresnel_ior = 0.f;                // TorranceSparrow: refractive index (> 1) for F
  bool operator==(const SpecularParams&) const = default;

  // K_s of channel c under either codec.
  float ks_value(uint32_t c) const;
};

Result<std::vector<uint8_t>> serialize_specular(const SpecularParams& specular);
Result<SpecularParams> parse_specular(std::span<const uint8_t> payload, const std::string& where);

}  // namespace wtex::container
