// --method eigen-texture: per-triangle PCA of the raw texels (Nishino et
// al.'s eigen-texture method, the paper's §1 comparison). For each face, the
// matrix with one row per sampling grid point (view) and one column per used
// texel and channel (the filled input of residual_fill.h) is stored as
//   its mean over the views, coded like the compact albedo (albedo_codec.h,
//   a 2-D db2 per patch) at step Δ/√views, and
//   k_f eigen-vectors of (input − decoded mean): a basis vector over the
//   texels and one coefficient per view each, quantized (eigen_texture_codec.h).
// A global greedy choice of the eigen-vectors, by energy gained per
// estimated byte, fills the byte budget of --ratio (measured on the real
// file and corrected until within the size tolerance), for each quantization
// step Δ of a short walk; the step with the best measured PSNR is kept.
#pragma once

#include <filesystem>

#include "encoder/core/encoder.h"

namespace wtex::encoder {

Result<EncodeReport> encode_eigen_texture(const SampledSession& session, const std::filesystem::path& output,
                                          const EncodeOptions& options, const ProgressFn& progress,
                                          EncodeReport report);

}  // namespace wtex::encoder
