// wtex-encode's pipeline as a list of named stages (docs/encoder.md,
// "Pipeline"): load → depth maps and shadow masks → sample+separate → fit →
// code parameters → residual+transform → select → write. What each method
// does in a stage is its own class (encoder/methods/, make_method.h).
#pragma once

#include <filesystem>

#include "common/core/result.h"
#include "encoder/core/encode_options.h"
#include "encoder/core/encode_report.h"
#include "encoder/core/session_sampling.h"

namespace wtex::encoder {

// The sampler settings an encode with these options uses: the method's
// fits decide whether cast-shadow rays are traced.
SamplingOptions sampling_options(const EncodeOptions& options);

// Encodes an already sampled session (wtex-rd samples once and encodes many
// times). Its patch size must equal options.sampling.patch_size. Written
// atomically: on any error no file is left at `output`, and an existing
// file there is kept.
Result<EncodeReport> encode_sampled(const SampledSession& session, const std::filesystem::path& output,
                                    const EncodeOptions& options, const EncodeObserver& observer = {});

// Validates the options and the output path, samples the session folder and
// encodes it into `output` (atomically, as encode_sampled). With a `cluster`
// of several processes (cluster.h, docs/scale.md) each samples and passes
// over its share of the faces, rank 0 writes the file, and every process
// returns only once it is written (or the error every process agreed on).
Result<EncodeReport> encode_session(const std::filesystem::path& session_dir, const std::filesystem::path& output,
                                    const EncodeOptions& options, const EncodeObserver& observer = {},
                                    const Cluster* cluster = nullptr);

}  // namespace wtex::encoder
