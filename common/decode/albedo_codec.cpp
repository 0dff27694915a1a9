#include "common/decode/albedo_codec.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/container/limits.h"
#include "common/container/varint.h"
#include "common/container/zstd_frame.h"
#include "common/wavelet/dwt_fast.h"
#include "common/wavelet/transform_spec.h"

namespace wtex::decode {

namespace {

// Orthonormal rows: luma (1,1,1)/√3 and two chroma axes, so the rotation
// keeps squared errors and its inverse is its transpose.
constexpr double kS3 = 0.57735026918962576;   // 1/√3
constexpr double kS2 = 0.70710678118654752;   // 1/√2
constexpr double kS6 = 0.40824829046386302;   // 1/√6
constexpr double kRotation[3][3] = {{kS3, kS3, kS3}, {kS2, 0.0, -kS2}, {kS6, -2.0 * kS6, kS6}};

// Levels for a tile side: down to a 2-sample coarsest band, at most 3.
uint32_t levels_for_tile(uint32_t tile) {
  const int l = wavelet::max_periodic_levels(tile) - 1;
  return static_cast<uint32_t>(std::clamp(l, 0, 3));
}

Error bad(ErrorCode code, const std::string& where, const std::string& what) {
  return make_error(code, where + ": coded albedo: " + what);
}

// Index of coefficient k of square t of plane p in the tiled planes, which
// hold squares back to back (square t = row-major over the atlas grid).
size_t tiled(size_t p, size_t t, size_t k, size_t squares, size_t per) { return (p * squares + t) * per + k; }

}  // namespace

Result<container::DiffuseParams> encode_albedo(std::span<const float> rgb, uint32_t width, uint32_t height,
                                               const AlbedoCodingOptions& o) {
  const uint32_t tile = o.tile;
  if (tile < 2 || width == 0 || height == 0 || width % tile != 0 || height % tile != 0)
    return make_error(ErrorCode::InvalidArgument, "coded albedo: atlas " + std::to_string(width) + "x" +
                                                      std::to_string(height) + " is not a grid of " +
                                                      std::to_string(tile) + "-texel squares");
  if (rgb.size() != size_t{width} * height * 3)
    return make_error(ErrorCode::InvalidArgument, "coded albedo: wrong number of texel values");
  if (!(o.step > 0) || !std::isfinite(o.step))
    return make_error(ErrorCode::InvalidArgument, "coded albedo: the step must be a positive number");
  const uint32_t levels = levels_for_tile(tile);
  const size_t cols = width / tile, squares = cols * (height / tile), per = size_t{tile} * tile;
  std::vector<float> planes(3 * squares * per);
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      const size_t t = (y / tile) * cols + x / tile, k = (y % tile) * tile + x % tile;
      const float* px = &rgb[(size_t{y} * width + x) * 3];
      for (size_t p = 0; p < 3; ++p)
        planes[tiled(p, t, k, squares, per)] =
            static_cast<float>(kRotation[p][0] * px[0] + kRotation[p][1] * px[1] + kRotation[p][2] * px[2]);
    }
  const int lv[2] = {static_cast<int>(levels), static_cast<int>(levels)};
  WTEX_TRY(wavelet::forward_blocks<float>(planes.data(), 3 * squares, Shape{tile, tile}, lv, wavelet::Wavelet::Db2));
  std::vector<uint8_t> raw;
  raw.reserve(planes.size());
  for (size_t p = 0; p < 3; ++p)
    for (size_t k = 0; k < per; ++k)
      for (size_t t = 0; t < squares; ++t) {
        // step > 0 checked above; albedo coefficients are far below 2^62·step.
        const double q = std::nearbyint(planes[tiled(p, t, k, squares, per)] / static_cast<double>(o.step));
        container::put_varint(raw, container::zigzag(static_cast<int64_t>(q)));
      }
  auto frame = container::zstd_compress(raw, o.zstd_level);
  if (!frame) return frame.error();
  CodedAlbedoHeader h{};
  h.header_bytes = sizeof(CodedAlbedoHeader);
  h.tile = tile;
  h.levels = levels;
  h.step = o.step;
  h.raw_bytes = raw.size();
  container::DiffuseParams d;
  d.codec = container::DiffuseCodec::Coded;
  d.coded_format = kAlbedoFormatDb2Tiles;
  d.width = width;
  d.height = height;
  d.channels = 3;
  d.coded.resize(sizeof h + frame->size());
  std::memcpy(d.coded.data(), &h, sizeof h);
  std::memcpy(d.coded.data() + sizeof h, frame->data(), frame->size());
  return d;
}

Result<std::vector<float>> decode_coded_albedo(const container::DiffuseParams& d, const std::string& where) {
  if (d.codec != container::DiffuseCodec::Coded || d.coded_format != kAlbedoFormatDb2Tiles)
    return bad(ErrorCode::Unsupported, where, "format " + std::to_string(d.coded_format) + " is not decoded by this build");
  if (d.channels != 3) return bad(ErrorCode::InvalidData, where, "needs 3 channels, not " + std::to_string(d.channels));
  if (d.coded.size() < sizeof(CodedAlbedoHeader))
    return bad(ErrorCode::Truncated, where, "blob of " + std::to_string(d.coded.size()) + " bytes has no header");
  CodedAlbedoHeader h;
  std::memcpy(&h, d.coded.data(), sizeof h);
  if (h.header_bytes != sizeof h) return bad(ErrorCode::InvalidData, where, "header size " + std::to_string(h.header_bytes));
  if (h.tile < 2 || h.tile > container::limits::kMaxPatchSize || d.width % h.tile != 0 || d.height % h.tile != 0)
    return bad(ErrorCode::InvalidData, where, "tile " + std::to_string(h.tile) + " does not divide the " +
                                                  std::to_string(d.width) + "x" + std::to_string(d.height) + " atlas");
  if (h.levels != levels_for_tile(h.tile))
    return bad(ErrorCode::InvalidData, where, std::to_string(h.levels) + " levels for tile " + std::to_string(h.tile));
  if (!(h.step > 0) || !std::isfinite(h.step)) return bad(ErrorCode::InvalidData, where, "step is not a positive number");
  const uint64_t values = uint64_t{d.width} * d.height * 3;  // both <= 65536 (atlas limits): no overflow
  // Caps before allocation: every value takes at least one byte.
  if (h.raw_bytes > container::limits::kMaxCodedAlbedoRawBytes)
    return bad(ErrorCode::LimitExceeded, where, "declares " + std::to_string(h.raw_bytes) +
                                                    " decompressed bytes, above the limit of " +
                                                    std::to_string(container::limits::kMaxCodedAlbedoRawBytes));
  if (h.raw_bytes < values)
    return bad(ErrorCode::InvalidData, where, std::to_string(h.raw_bytes) + " bytes cannot hold " +
                                                  std::to_string(values) + " values");
  auto raw = container::zstd_decompress(std::span<const uint8_t>(d.coded).subspan(sizeof h), h.raw_bytes,
                                        where + ": coded albedo");
  if (!raw) return raw.error();
  const uint32_t tile = h.tile;
  const size_t cols = d.width / tile, squares = cols * (d.height / tile), per = size_t{tile} * tile;
  std::vector<float> planes(3 * squares * per);
  container::VarintReader r(*raw);
  for (size_t p = 0; p < 3; ++p)
    for (size_t k = 0; k < per; ++k)
      for (size_t t = 0; t < squares; ++t) {
        uint64_t z = 0;
        if (!r.read(z)) return bad(ErrorCode::InvalidData, where, "stream ends before the last value");
        planes[tiled(p, t, k, squares, per)] = static_cast<float>(static_cast<double>(container::unzigzag(z)) * h.step);
      }
  if (r.remaining() != 0) return bad(ErrorCode::InvalidData, where, "bytes follow the last value");
  const int lv[2] = {static_cast<int>(h.levels), static_cast<int>(h.levels)};
  WTEX_TRY(wavelet::inverse_blocks<float>(planes.data(), 3 * squares, Shape{tile, tile}, lv, wavelet::Wavelet::Db2));
  std::vector<float> rgb(values);
  for (uint32_t y = 0; y < d.height; ++y)
    for (uint32_t x = 0; x < d.width; ++x) {
      const size_t t = (y / tile) * cols + x / tile, k = (y % tile) * tile + x % tile;
      float* px = &rgb[(size_t{y} * d.width + x) * 3];
      for (size_t c = 0; c < 3; ++c) {
        double v = 0;
        for (size_t p = 0; p < 3; ++p) v += kRotation[p][c] * planes[tiled(p, t, k, squares, per)];  // transpose
        px[c] = static_cast<float>(v);
      }
    }
  return rgb;
}

}  // namespace wtex::decode
