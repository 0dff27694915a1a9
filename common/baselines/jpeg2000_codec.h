// OpenJPEG (libopenjp2) in memory: one 3-component image of unsigned
// integer samples to a raw J2K codestream at a byte budget, and back. The
// JPEG 2000 baseline (docs/encoder.md, "Methods") codes every view's texel
// atlas with it; wtex-eval decodes with it.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/core/result.h"

namespace wtex::baselines {

struct J2kImage {
  uint32_t width = 0, height = 0;
  uint32_t precision = 12;        // bits per sample
  std::vector<uint16_t> samples;  // planar: component c, row y, column x at (c·height + y)·width + x
};

struct J2kEncodeOptions {
  // The codestream must not exceed this many bytes (OpenJPEG's rate
  // allocation, tcp_rates plus max_cs_size). 0: lossless-sized (rate 1).
  uint64_t max_bytes = 0;
  int resolutions = 6;  // capped by the image size
};

// Irreversible 9/7 wavelet with the RGB→YCbCr component transform (MCT),
// one quality layer, PCRD rate allocation. InvalidArgument for an image that
// is not 3 components of width·height samples; Unsupported when OpenJPEG
// refuses (the message carries OpenJPEG's own).
Result<std::vector<uint8_t>> encode_j2k(const J2kImage& image, const J2kEncodeOptions& options);

// Decodes a raw J2K codestream that must hold 3 components of `width` ×
// `height` samples at `precision` bits (InvalidData naming `where` if not).
Result<J2kImage> decode_j2k(std::span<const uint8_t> codestream, uint32_t width, uint32_t height, uint32_t precision,
                            const std::string& where);

}  // namespace wtex::baselines
