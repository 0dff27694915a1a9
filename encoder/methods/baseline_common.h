// What the two baseline methods (eigen-texture, jpeg2000) share: their
// storage rule, the sections every container holds (metadata, mesh, atlas),
// the filled raw input of each face, and scoring a finished file with the
// CPU decoder wtex-eval uses (so the encoder reports exactly what wtex-eval
// measures).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "encoder/core/container_assembly.h"
#include "encoder/core/encode_options.h"
#include "encoder/core/session_sampling.h"

namespace wtex::encoder {

// The baselines store their own quantized, entropy-coded data: paper storage
// (the paper has no such baseline) is refused.
Status check_baseline_storage(const EncodeOptions& options);

// Metadata (method, sampling axes, camera, lights, sampler settings), mesh
// and atlas: no albedo, lobe or coefficients. InvalidArgument when the
// session has no valid sample.
Status baseline_base_parts(const SampledSession& in, const EncodeOptions& options, ContainerParts& parts);

// The filled input of one face: three [x][y][grid] blocks (residual_blocks.h
// with BlockContent::Input: invisible samples interpolated along the
// sampling axes, unused half mirrored).
Status baseline_face_input(const SampledSession& in, size_t face, std::vector<float> (&blocks)[3]);

// Serializes `parts` and checks the bytes with the container reader.
Result<BuiltContainer> build_baseline_file(const ContainerParts& parts);

// Texel-space PSNR of a finished file over every valid sample (MAX = 255 on
// 8-bit-scaled values), decoded by common/baselines exactly as wtex-eval does.
Result<double> score_baseline_file(const SampledSession& in, const std::vector<uint8_t>& file, int threads);

// "impossible budget: ..." errors, the wording wtex-rd recognises.
Error impossible_budget(const EncodeOptions& options, double target_bytes, const std::string& why);

}  // namespace wtex::encoder
