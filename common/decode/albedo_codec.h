// The lossy albedo coder of compact storage: DiffuseCodec::Coded with
// coded_format kAlbedoFormatDb2Tiles (docs/container.md, "coded albedo").
//
// The atlas is cut into tile x tile squares (tile = the atlas patch size,
// so one square is one face's patch). RGB is rotated by an orthonormal
// matrix into a luma and two chroma planes, each square of each plane goes
// through a periodized 2-D db2 DWT, and every coefficient is quantized to
// round(c / step). Both steps are orthonormal, so the RMS albedo error is at
// most step / 2 (Parseval). The quantized integers are zigzag varints,
// ordered plane, then position inside the square, then square, so that the
// mostly-zero fine bands of all squares form long runs for zstd.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/container/diffuse_section.h"
#include "common/core/result.h"

namespace wtex::decode {

inline constexpr uint32_t kAlbedoFormatDb2Tiles = 1;

// First bytes of the blob, then one zstd frame of raw_bytes decompressed bytes.
struct CodedAlbedoHeader {
  uint32_t header_bytes;  // sizeof(CodedAlbedoHeader)
  uint32_t tile;          // square side; width and height are multiples of it
  uint32_t levels;        // DWT levels per axis, tile divisible by 2^levels
  float step;             // quantization step (albedo units), > 0
  uint64_t raw_bytes;     // decompressed size of the varint stream
  uint64_t reserved;
};
static_assert(sizeof(CodedAlbedoHeader) == 32);

struct AlbedoCodingOptions {
  uint32_t tile = 16;
  float step = 1.0f / 255.0f;
  int zstd_level = 9;  // the byte split codes the albedo once per step: keep it quick
};

// rgb: width·height·3 floats, (y·width + x)·3 + c. Fills a Coded DiffuseParams.
Result<container::DiffuseParams> encode_albedo(std::span<const float> rgb, uint32_t width, uint32_t height,
                                               const AlbedoCodingOptions& options);

// The inverse: width·height·3 floats in the same order. InvalidData,
// Truncated or LimitExceeded (naming `where`) for a blob that is not one.
Result<std::vector<float>> decode_coded_albedo(const container::DiffuseParams& diffuse, const std::string& where);

}  // namespace wtex::decode
