// --method jpeg2000: every sampling grid point's texel atlas (the filled raw
// input, unused half-patches mirrored) as one OpenJPEG codestream, 3
// components of 12-bit samples, irreversible 9/7 wavelet with the colour
// transform. Rate control: OpenJPEG's rate (tcp_rates) and byte cap
// (max_cs_size) at an equal share of the budget per view, then the share is
// corrected on the measured file until it is within the size tolerance.
#pragma once

#include <filesystem>

#include "encoder/core/encoder.h"

namespace wtex::encoder {

Result<EncodeReport> encode_jpeg2000(const SampledSession& session, const std::filesystem::path& output,
                                     const EncodeOptions& options, const ProgressFn& progress, EncodeReport report);

}  // namespace wtex::encoder
