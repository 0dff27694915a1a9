#include "encoder/core/encode_options.h"

namespace wtex::encoder {

const char* method_name(Method m) {
  switch (m) {
    case Method::WaveletTexture: return "wavelet-texture";
    case Method::ModelOnly: return "model-only";
    case Method::ImageBased: return "image-based";
    case Method::EigenTexture: return "eigen-texture";
    case Method::Jpeg2000: return "jpeg2000";
  }
  return "unknown";
}

Result<Method> parse_method(const std::string& name) {
  for (Method m : {Method::WaveletTexture, Method::ModelOnly, Method::ImageBased, Method::EigenTexture, Method::Jpeg2000})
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

}  // namespace wtex::encoder
