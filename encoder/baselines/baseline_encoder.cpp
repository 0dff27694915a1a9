#include "encoder/baselines/baseline_encoder.h"

#include "encoder/baselines/eigen_texture_encoder.h"
#include "encoder/baselines/jpeg2000_encoder.h"

namespace wtex::encoder {

Result<EncodeReport> encode_baseline(const SampledSession& in, const std::filesystem::path& output,
                                     const EncodeOptions& o, const ProgressFn& progress, EncodeReport report) {
  if (o.storage != Storage::Compact)
    return make_error(ErrorCode::InvalidArgument,
                      std::string(method_name(o.method)) +
                          " has no paper storage mode (the paper has no such baseline); it always stores its own "
                          "quantized, entropy-coded data: use --storage compact");
  if (in.cache.valid_samples() == 0)
    return make_error(ErrorCode::InvalidArgument, in.session.dir.string() + ": the session has no valid texel sample");
  if (o.method == Method::EigenTexture) return encode_eigen_texture(in, output, o, progress, std::move(report));
  return encode_jpeg2000(in, output, o, progress, std::move(report));
}

}  // namespace wtex::encoder
