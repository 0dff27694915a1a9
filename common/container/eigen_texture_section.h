// The eigen-texture section (type 7, docs/container.md §2.8): the
// per-triangle PCA baseline of Nishino et al. Each face's views × texels
// matrix is stored as a coded mean patch plus a few eigen-vectors (basis)
// with one coefficient per view each. This file knows the payload layout and
// checks its bounds; the quantized component stream and the mean blob are
// decoded by common/baselines/eigen_texture_decoder.h, which checks the rest.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/core/result.h"

namespace wtex::container {

inline constexpr uint16_t kEigenTexturePayloadMajor = 1;

struct EigenTextureHeader {
  uint32_t header_bytes;
  uint32_t face_count;       // must equal the mesh's
  uint32_t patch_size;       // m, must equal the atlas's
  uint32_t views;            // rows of each face's matrix: the sampling grid points
  uint32_t channels;         // 3
  uint32_t component_count;  // eigen-vectors kept over all faces
  float step;                // quantization step of the coefficients (linear units), > 0
  uint32_t mean_format;      // coded_format of the mean blob (1: the db2-tiles albedo coder)
  uint32_t mean_width;       // the mean atlas, equal to the atlas size
  uint32_t mean_height;
  uint64_t mean_offset;
  uint64_t mean_size;
  uint64_t stream_offset;      // one zstd frame of varints
  uint64_t stream_size;
  uint64_t stream_raw_bytes;   // its decompressed size
  uint64_t reserved[2];
};
static_assert(sizeof(EigenTextureHeader) == 96);
static_assert(offsetof(EigenTextureHeader, step) == 24);
static_assert(offsetof(EigenTextureHeader, mean_offset) == 40);
static_assert(offsetof(EigenTextureHeader, stream_raw_bytes) == 72);

struct EigenTextureParams {
  uint32_t face_count = 0;
  uint32_t patch_size = 0;
  uint32_t views = 0;
  uint32_t channels = 3;
  uint32_t component_count = 0;
  float step = 0;
  uint32_t mean_format = 0;
  uint32_t mean_width = 0, mean_height = 0;
  std::vector<uint8_t> mean;    // coded blob, read by the albedo coder `mean_format`
  uint64_t stream_raw_bytes = 0;
  std::vector<uint8_t> stream;  // zstd frame
  bool operator==(const EigenTextureParams&) const = default;
};

Result<std::vector<uint8_t>> serialize_eigen_texture(const EigenTextureParams& params);
Result<EigenTextureParams> parse_eigen_texture(std::span<const uint8_t> payload, const std::string& where);

}  // namespace wtex::container
