#include "common/decode/decoded_parameters.h"

#include "common/decode/albedo_codec.h"

namespace wtex::decode {

Result<AlbedoAtlas> decode_albedo(const container::DiffuseParams& d) {
  AlbedoAtlas a;
  if (d.codec == container::DiffuseCodec::Coded) {
    auto rgb = decode_coded_albedo(d, "diffuse");
    if (!rgb) return rgb.error();
    a.width = d.width;
    a.height = d.height;
    a.rgb = std::move(rgb.value());
    return a;
  }
  a.width = d.width;
  a.height = d.height;
  a.rgb.resize(static_cast<size_t>(d.width) * d.height * 3);
  const uint32_t ch = d.channels;
  for (uint32_t y = 0; y < d.height; ++y)
    for (uint32_t x = 0; x < d.width; ++x)
      for (uint32_t c = 0; c < 3; ++c)
        // One-channel albedo maps replicate to RGB.
        a.rgb[(static_cast<size_t>(y) * d.width + x) * 3 + c] = d.albedo_at(x, y, ch >= 3 ? c : 0);
  return a;
}

Lobe decode_lobe(const container::SpecularParams& s) {
  Lobe l;
  l.model = s.model;
  for (uint32_t c = 0; c < 3; ++c) l.ks[c] = s.ks_value(s.channels >= 3 ? c : 0);
  l.sigma = s.sigma;
  l.fresnel_ior = s.fresnel_ior;
  return l;
}

}  // namespace wtex::decode
