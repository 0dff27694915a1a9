#include "common/container/diffuse_section.h"

#include <cmath>

#include "common/container/byte_io.h"
#include "common/container/format.h"
#include "common/container/limits.h"

namespace wtex::container {

namespace {

Error bad(ErrorCode code, const std::string& where, const std::string& what) {
  return make_error(code, where + ": " + what);
}

Status check_dimensions(uint32_t codec, uint32_t w, uint32_t h, uint32_t c, const std::string& where,
                        ErrorCode code) {
  if (codec > static_cast<uint32_t>(DiffuseCodec::Coded))
    return bad(ErrorCode::Unsupported, where, "unknown diffuse codec " + std::to_string(codec));
  if (w == 0 || h == 0 || c == 0) return bad(code, where, "albedo atlas has a zero dimension");
  if (c > limits::kMaxChannels) return bad(code, where, "albedo channel count " + std::to_string(c) + " is not in 1..4");
  if (w > limits::kMaxAtlasSide || h > limits::kMaxAtlasSide)
    return bad(ErrorCode::LimitExceeded, where, "albedo atlas " + std::to_string(w) + "x" + std::to_string(h) +
                                                    " is above the limit of " + std::to_string(limits::kMaxAtlasSide) +
                                                    " per side");
  return ok_status();
}

uint64_t texel_values(const DiffuseParams& d) { return uint64_t{d.width} * d.height * d.channels; }

Status validate(const DiffuseParams& d, const std::string& where, ErrorCode code) {
  WTEX_TRY(check_dimensions(static_cast<uint32_t>(d.codec), d.width, d.height, d.channels, where, code));
  switch (d.codec) {
    case DiffuseCodec::Float32:
      if (d.albedo.size() != texel_values(d)) return bad(code, where, "albedo does not hold width*height*channels floats");
      for (size_t i = 0; i < d.albedo.size(); ++i)
        if (!std::isfinite(d.albedo[i]) || d.albedo[i] < 0.f)
          return bad(code, where, "albedo value " + std::to_string(i) + " is negative or not finite");
      break;
    case DiffuseCodec::UInt8Scaled:
      if (d.quantized.size() != texel_values(d))
        return bad(code, where, "quantized albedo does not hold width*height*channels bytes");
      if (!std::isfinite(d.scale) || d.scale <= 0.f) return bad(code, where, "albedo scale is not a positive number");
      break;
    case DiffuseCodec::Coded:
      if (d.coded.empty()) return bad(code, where, "coded albedo blob is empty");
      if (d.coded_format == 0) return bad(code, where, "coded albedo has no coder id (coded_format 0)");
      break;
  }
  return ok_status();
}

}  // namespace

const char* diffuse_codec_name(DiffuseCodec codec) {
  switch (codec) {
    case DiffuseCodec::Float32: return "float32";
    case DiffuseCodec::UInt8Scaled: return "uint8-scaled";
    case DiffuseCodec::Coded: return "coded";
  }
  return "unknown";
}

float DiffuseParams::albedo_at(uint32_t x, uint32_t y, uint32_t c) const {
  uint64_t i = (uint64_t{y} * width + x) * channels + c;
  if (codec == DiffuseCodec::UInt8Scaled) return static_cast<float>(quantized[i]) * scale;
  return albedo[i];
}

Result<std::vector<uint8_t>> serialize_diffuse(const DiffuseParams& d) {
  WTEX_TRY(validate(d, "diffuse", ErrorCode::InvalidArgument));
  DiffuseHeader h{};
  h.header_bytes = sizeof(DiffuseHeader);
  h.codec = static_cast<uint32_t>(d.codec);
  h.width = d.width;
  h.height = d.height;
  h.channels = d.channels;
  PayloadBuilder b(sizeof(DiffuseHeader));
  switch (d.codec) {
    case DiffuseCodec::Float32:
      h.data_offset = b.append_array(d.albedo);
      h.data_size = d.albedo.size() * sizeof(float);
      break;
    case DiffuseCodec::UInt8Scaled:
      h.scale = d.scale;
      h.data_offset = b.append_array(d.quantized);
      h.data_size = d.quantized.size();
      break;
    case DiffuseCodec::Coded:
      h.coded_format = d.coded_format;
      h.data_offset = b.append_array(d.coded);
      h.data_size = d.coded.size();
      break;
  }
  b.set_header(h);
  return b.take();
}

Result<DiffuseParams> parse_diffuse(std::span<const uint8_t> payload, const std::string& where) {
  auto hr = load_payload_header<DiffuseHeader>(payload, where);
  if (!hr) return hr.error();
  const DiffuseHeader& h = *hr;
  WTEX_TRY(check_dimensions(h.codec, h.width, h.height, h.channels, where, ErrorCode::InvalidData));
  DiffuseParams d;
  d.codec = static_cast<DiffuseCodec>(h.codec);
  d.width = h.width;
  d.height = h.height;
  d.channels = h.channels;
  const uint64_t n = texel_values(d);
  WTEX_TRY(check_array(payload, h.header_bytes, h.data_offset, h.data_size, 1, where, "albedo data"));
  const uint8_t* data = payload.data() + h.data_offset;
  switch (d.codec) {
    case DiffuseCodec::Float32:
      if (h.data_size != n * sizeof(float))
        return bad(ErrorCode::InvalidData, where, "float32 albedo holds " + std::to_string(h.data_size) +
                                                      " bytes, not " + std::to_string(n * sizeof(float)));
      d.albedo.resize(n);
      std::memcpy(d.albedo.data(), data, n * sizeof(float));
      break;
    case DiffuseCodec::UInt8Scaled:
      if (h.data_size != n)
        return bad(ErrorCode::InvalidData, where, "uint8 albedo holds " + std::to_string(h.data_size) +
                                                      " bytes, not " + std::to_string(n));
      d.scale = h.scale;
      d.quantized.assign(data, data + n);
      break;
    case DiffuseCodec::Coded:
      d.coded_format = h.coded_format;
      d.coded.assign(data, data + h.data_size);
      break;
  }
  WTEX_TRY(validate(d, where, ErrorCode::InvalidData));
  return d;
}

}  // namespace wtex::container
