// What the two baseline encoders share: the sections every container holds
// (metadata, mesh, atlas), the filled raw input of each face, and scoring a
// finished file with the CPU decoder wtex-eval uses (so the encoder reports
// exactly what wtex-eval measures).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "encoder/core/container_assembly.h"
#include "encoder/core/encoder.h"

namespace wtex::encoder {

// Metadata (method, sampling axes, camera, lights, sampler settings), mesh
// and atlas: no albedo, lobe or coefficients.
Status baseline_base_parts(const SampledSession& in, const EncodeOptions& options, ContainerParts& parts);

// The filled input of one face: three [x][y][grid] blocks (residual_blocks.h
// with BlockContent::Input: invisible samples interpolated along the
// sampling axes, unused half mirrored).
void baseline_face_input(const SampledSession& in, size_t face, std::vector<float> (&blocks)[3]);

// Serializes `parts`, checks the bytes with the container reader, and
// measures them. `file` receives the bytes.
struct MeasuredFile {
  std::vector<uint8_t> file;
  uint64_t container_bytes = 0;  // without the mesh section
};
Result<MeasuredFile> build_baseline_file(const ContainerParts& parts);

// Texel-space PSNR of a finished file over every valid sample (MAX = 255 on
// 8-bit-scaled values), decoded by common/baselines exactly as wtex-eval does.
Result<double> score_baseline_file(const SampledSession& in, const std::vector<uint8_t>& file, int threads);

// "impossible budget: ..." errors, the wording wtex-rd recognises.
Error impossible_budget(const EncodeOptions& options, double target_bytes, const std::string& why);

}  // namespace wtex::encoder
