// wtex-encode --method eigen-texture | jpeg2000: the two baselines of the
// rate-distortion comparison (docs/encoder.md, "Methods"). Both code the raw
// texel samples (no reflection model), filled by the same rule as every
// other method (residual_fill.h), and land on the byte budget of --ratio.
#pragma once

#include <filesystem>

#include "encoder/core/encoder.h"

namespace wtex::encoder {

// Dispatched from encode_sampled() for is_baseline_method(options.method),
// with the report's session figures (samples, raw bytes, load stages)
// already filled. Writes atomically: on any error, `output` is left as it was.
Result<EncodeReport> encode_baseline(const SampledSession& session, const std::filesystem::path& output,
                                     const EncodeOptions& options, const ProgressFn& progress, EncodeReport report);

}  // namespace wtex::encoder
