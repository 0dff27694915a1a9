#include "encoder/core/encode_options.h"

namespace wtex::encoder {

const char* method_name(MethodId m) {
  switch (m) {
    case MethodId::WaveletTexture: return "wavelet-texture";
    case MethodId::ModelOnly: return "model-only";
    case MethodId::ImageBased: return "image-based";
    case MethodId::EigenTexture: return "eigen-texture";
    case MethodId::Jpeg2000: return "jpeg2000";
  }
  return "unknown";
}

Result<MethodId> parse_method(const std::string& name) {
  for (MethodId m : {MethodId::WaveletTexture, MethodId::ModelOnly, MethodId::ImageBased, MethodId::EigenTexture,
                     MethodId::Jpeg2000})
    if (name == method_name(m)) return m;
  return make_error(ErrorCode::InvalidArgument, "unknown method '" + name +
                                                    "' (expected wavelet-texture, model-only, image-based, "
                                                    "eigen-texture, jpeg2000)");
}

const char* storage_name(Storage s) { return s == Storage::Paper ? "paper" : "compact"; }

Result<Storage> parse_storage(const std::string& name) {
  if (name == "paper") return Storage::Paper;
  if (name == "compact") return Storage::Compact;
  return make_error(ErrorCode::InvalidArgument, "unknown storage '" + name + "' (expected paper or compact)");
}

Result<TexelDensity> parse_texel_density(const std::string& name) {
  if (name == "fixed") return TexelDensity::Fixed;
  if (name == "auto") return TexelDensity::Auto;
  return make_error(ErrorCode::InvalidArgument, "unknown texel density '" + name + "' (expected fixed or auto)");
}

const char* texel_density_name(TexelDensity d) { return d == TexelDensity::Auto ? "auto" : "fixed"; }

Result<SampleStorage> parse_sample_storage(const std::string& name) {
  if (name == "auto") return SampleStorage::Auto;
  if (name == "memory") return SampleStorage::Memory;
  if (name == "disk") return SampleStorage::Disk;
  return make_error(ErrorCode::InvalidArgument, "unknown sample store '" + name + "' (expected auto, memory or disk)");
}

}  // namespace wtex::encoder
