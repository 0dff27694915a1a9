// The JPEG 2000 section (type 8, docs/container.md §2.9): the baseline that
// codes each view's texel atlas with OpenJPEG. One J2K codestream per
// sampling grid point, 3 components each, samples = linear value / scale.
// This file knows the payload layout and checks its bounds; the codestreams
// are decoded by common/baselines/jpeg2000_codec.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/core/result.h"

namespace wtex::container {

inline constexpr uint16_t kJpeg2000PayloadMajor = 1;

struct Jpeg2000Header {
  uint32_t header_bytes;
  uint32_t views;      // codestreams, one per sampling grid point
  uint32_t width;      // each atlas image, equal to the atlas size
  uint32_t height;
  uint32_t channels;   // components per codestream (3)
  uint32_t precision;  // bits per sample, 1..16
  float scale;         // linear value = sample * scale, finite and > 0
  uint32_t reserved0;
  uint64_t table_offset;  // views x {u64 offset, u64 size}, offsets from the payload start
  uint64_t reserved1[3];
};
static_assert(sizeof(Jpeg2000Header) == 64);
static_assert(offsetof(Jpeg2000Header, scale) == 24);
static_assert(offsetof(Jpeg2000Header, table_offset) == 32);

struct Jpeg2000Params {
  uint32_t width = 0, height = 0;
  uint32_t channels = 3;
  uint32_t precision = 12;
  float scale = 0;
  std::vector<std::vector<uint8_t>> codestreams;  // one per view
  bool operator==(const Jpeg2000Params&) const = default;
};

Result<std::vector<uint8_t>> serialize_jpeg2000(const Jpeg2000Params& params);
Result<Jpeg2000Params> parse_jpeg2000(std::span<const uint8_t> payload, const std::string& where);

}  // namespace wtex::container
