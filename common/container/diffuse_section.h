// The diffuse parameters section: the Lambert albedo K_d of every atlas texel
// (docs/container.md, "diffuse"). The codec field says how it is stored; new
// codecs get new values without changing the section layout.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/core/result.h"

namespace wtex::container {

enum class DiffuseCodec : uint32_t {
  Float32 = 0,      // width*height*channels float32
  UInt8Scaled = 1,  // width*height*channels uint8, albedo = byte * scale (the paper's 1 byte)
  Coded = 2,        // an opaque blob; coded_format names the coder that reads it
};
const char* diffuse_codec_name(DiffuseCodec codec);

struct DiffuseParams {
  DiffuseCodec codec = DiffuseCodec::Float32;
  uint32_t width = 0;  // equals the atlas width
  uint32_t height = 0;
  uint32_t channels = 3;
  std::vector<float> albedo;       // Float32: texel (x, y) channel c at (y*width + x)*channels + c
  std::vector<uint8_t> quantized;  // UInt8Scaled, same order
  float scale = 0.f;               // UInt8Scaled
  uint32_t coded_format = 0;       // Coded: non-zero id of the coder
  std::vector<uint8_t> coded;      // Coded
  bool operator==(const DiffuseParams&) const = default;

  // Albedo of one texel for the Float32 and UInt8Scaled codecs (Coded blobs
  // are decoded by their coder). Indices must be in range.
  float albedo_at(uint32_t x, uint32_t y, uint32_t c) const;
};

Result<std::vector<uint8_t>> serialize_diffuse(const DiffuseParams& diffuse);
Result<DiffuseParams> parse_diffuse(std::span<const uint8_t> payload, const std::string& where);

}  // namespace wtex::container
