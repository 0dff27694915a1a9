#include "common/container/eigen_texture_section.h"

#include <cmath>

#include "common/container/byte_io.h"
#include "common/container/limits.h"

namespace wtex::container {

namespace {

Error bad(ErrorCode code, const std::string& where, const std::string& what) {
  return make_error(code, where + ": " + what);
}

Status validate(const EigenTextureParams& p, const std::string& where, ErrorCode code) {
  if (p.face_count == 0 || p.face_count > limits::kMaxFaces)
    return bad(code, where, "eigen-texture face count " + std::to_string(p.face_count) + " is not in 1..2^24");
  if (p.patch_size < 2 || p.patch_size > limits::kMaxPatchSize)
    return bad(code, where, "eigen-texture patch size " + std::to_string(p.patch_size) + " is not in 2..1024");
  if (p.views == 0 || p.views > limits::kMaxAxisValues)
    return bad(code, where, "eigen-texture view count " + std::to_string(p.views) + " is not in 1..65536");
  if (p.channels != 3) return bad(code, where, "eigen-texture channel count " + std::to_string(p.channels) + " is not 3");
  if (!std::isfinite(p.step) || !(p.step > 0)) return bad(code, where, "eigen-texture step is not a positive number");
  if (p.mean_format == 0 || p.mean.empty()) return bad(code, where, "eigen-texture mean blob is missing");
  if (p.mean_width == 0 || p.mean_height == 0 || p.mean_width > limits::kMaxAtlasSide ||
      p.mean_height > limits::kMaxAtlasSide)
    return bad(code, where, "eigen-texture mean atlas " + std::to_string(p.mean_width) + "x" +
                                std::to_string(p.mean_height) + " is not in 1..65536 per side");
  if (p.stream.empty()) return bad(code, where, "eigen-texture component stream is empty");
  if (p.stream_raw_bytes == 0 || p.stream_raw_bytes > limits::kMaxCompactRawBytes)
    return bad(p.stream_raw_bytes == 0 ? code : ErrorCode::LimitExceeded, where,
               "eigen-texture stream declares " + std::to_string(p.stream_raw_bytes) +
                   " decompressed bytes, not in 1..1 GiB");
  // Every face writes at least its component count (one varint byte).
  if (p.stream_raw_bytes < p.face_count)
    return bad(code, where, "eigen-texture stream is shorter than one byte per face");
  return ok_status();
}

}  // namespace

Result<std::vector<uint8_t>> serialize_eigen_texture(const EigenTextureParams& p) {
  WTEX_TRY(validate(p, "eigen-texture", ErrorCode::InvalidArgument));
  EigenTextureHeader h{};
  h.header_bytes = sizeof(EigenTextureHeader);
  h.face_count = p.face_count;
  h.patch_size = p.patch_size;
  h.views = p.views;
  h.channels = p.channels;
  h.component_count = p.component_count;
  h.step = p.step;
  h.mean_format = p.mean_format;
  h.mean_width = p.mean_width;
  h.mean_height = p.mean_height;
  PayloadBuilder b(sizeof(EigenTextureHeader));
  h.mean_offset = b.append_array(p.mean);
  h.mean_size = p.mean.size();
  h.stream_offset = b.append_array(p.stream);
  h.stream_size = p.stream.size();
  h.stream_raw_bytes = p.stream_raw_bytes;
  b.set_header(h);
  return b.take();
}

Result<EigenTextureParams> parse_eigen_texture(std::span<const uint8_t> payload, const std::string& where) {
  auto hr = load_payload_header<EigenTextureHeader>(payload, where);
  if (!hr) return hr.error();
  const EigenTextureHeader& h = *hr;
  EigenTextureParams p;
  p.face_count = h.face_count;
  p.patch_size = h.patch_size;
  p.views = h.views;
  p.channels = h.channels;
  p.component_count = h.component_count;
  p.step = h.step;
  p.mean_format = h.mean_format;
  p.mean_width = h.mean_width;
  p.mean_height = h.mean_height;
  p.stream_raw_bytes = h.stream_raw_bytes;
  WTEX_TRY(check_array(payload, h.header_bytes, h.mean_offset, h.mean_size, 1, where, "eigen-texture mean"));
  WTEX_TRY(check_array(payload, h.header_bytes, h.stream_offset, h.stream_size, 1, where, "eigen-texture stream"));
  const uint8_t* mean = payload.data() + h.mean_offset;
  const uint8_t* stream = payload.data() + h.stream_offset;
  p.mean.assign(mean, mean + h.mean_size);
  p.stream.assign(stream, stream + h.stream_size);
  WTEX_TRY(validate(p, where, ErrorCode::InvalidData));
  return p;
}

}  // namespace wtex::container
