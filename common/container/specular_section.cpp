#include "common/container/specular_section.h"

#include <cmath>

#include "common/container/byte_io.h"
#include "common/container/format.h"
#include "common/container/limits.h"

namespace wtex::container {

namespace {

Error bad(ErrorCode code, const std::string& where, const std::string& what) {
  return make_error(code, where + ": " + what);
}

Status validate(const SpecularParams& s, const std::string& where, ErrorCode code) {
  if (static_cast<uint32_t>(s.model) > static_cast<uint32_t>(SpecularModel::TorranceSparrow))
    return bad(ErrorCode::Unsupported, where, "unknown specular model " + std::to_string(static_cast<uint32_t>(s.model)));
  if (static_cast<uint32_t>(s.codec) > static_cast<uint32_t>(SpecularCodec::Paper))
    return bad(ErrorCode::Unsupported, where, "unknown specular codec " + std::to_string(static_cast<uint32_t>(s.codec)));
  if (s.channels == 0 || s.channels > limits::kMaxChannels)
    return bad(code, where, "specular channel count " + std::to_string(s.channels) + " is not in 1..4");
  if (s.codec == SpecularCodec::Paper && (!std::isfinite(s.ks_scale) || s.ks_scale <= 0.f))
    return bad(code, where, "K_s scale is not a positive number");
  for (uint32_t c = 0; c < s.channels; ++c) {
    float ks = s.ks_value(c);
    if (!std::isfinite(ks) || ks < 0.f) return bad(code, where, "K_s of channel " + std::to_string(c) + " is negative or not finite");
  }
  if (s.model != SpecularModel::None) {
    // sigma divides the lobe exponent (alpha^2 / 2 sigma^2): zero would form 0/0.
    if (!std::isfinite(s.sigma) || s.sigma <= 0.f) return bad(code, where, "sigma is not a positive number");
  }
  if (s.model == SpecularModel::TorranceSparrow && (!std::isfinite(s.fresnel_ior) || s.fresnel_ior <= 1.f))
    return bad(code, where, "Fresnel refractive index is not a number above 1");
  return ok_status();
}

}  // namespace

const char* specular_model_name(SpecularModel model) {
  switch (model) {
    case SpecularModel::None: return "none";
    case SpecularModel::SimplifiedTorranceSparrow: return "simplified-torrance-sparrow";
    case SpecularModel::TorranceSparrow: return "torrance-sparrow";
  }
  return "unknown";
}

const char* specular_codec_name(SpecularCodec codec) {
  switch (codec) {
    case SpecularCodec::Float32: return "float32";
    case SpecularCodec::Paper: return "paper";
  }
  return "unknown";
}

float SpecularParams::ks_value(uint32_t c) const {
  if (codec == SpecularCodec::Paper) return static_cast<float>(ks_quantized[c]) * ks_scale;
  return ks[c];
}

Result<std::vector<uint8_t>> serialize_specular(const SpecularParams& s) {
  WTEX_TRY(validate(s, "specular", ErrorCode::InvalidArgument));
  SpecularHeader h{};
  h.header_bytes = sizeof(SpecularHeader);
  h.model = static_cast<uint32_t>(s.model);
  h.codec = static_cast<uint32_t>(s.codec);
  h.channels = s.channels;
  // Only the fields of the chosen codec are written; the others stay zero so
  // a stale value never reaches the file.
  for (uint32_t c = 0; c < s.channels; ++c) {
    if (s.codec == SpecularCodec::Float32) h.ks[c] = s.ks[c];
    else h.ks_quantized[c] = s.ks_quantized[c];
  }
  if (s.codec == SpecularCodec::Paper) h.ks_scale = s.ks_scale;
  h.sigma = s.sigma;
  h.fresnel_ior = s.fresnel_ior;
  std::vector<uint8_t> out;
  append_record(out, h);
  return out;
}

Result<SpecularParams> parse_specular(std::span<const uint8_t> payload, const std::string& where) {
  auto hr = load_payload_header<SpecularHeader>(payload, where);
  if (!hr) return hr.error();
  const SpecularHeader& h = *hr;
  SpecularParams s;
  s.model = static_cast<SpecularModel>(h.model);
  s.codec = static_cast<SpecularCodec>(h.codec);
  s.channels = h.channels;
  if (s.channels == 0 || s.channels > limits::kMaxChannels)
    return bad(ErrorCode::InvalidData, where, "specular channel count " + std::to_string(s.channels) + " is not in 1..4");
  for (uint32_t c = 0; c < s.channels; ++c) {
    if (h.codec == static_cast<uint32_t>(SpecularCodec::Paper)) s.ks_quantized[c] = h.ks_quantized[c];
    else s.ks[c] = h.ks[c];
  }
  if (h.codec == static_cast<uint32_t>(SpecularCodec::Paper)) s.ks_scale = h.ks_scale;
  s.sigma = h.sigma;
  s.fresnel_ior = h.fresnel_ior;
  WTEX_TRY(validate(s, where, ErrorCode::InvalidData));
  return s;
}

}  // namespace wtex::container
