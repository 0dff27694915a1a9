// Where a model-based container's error comes from (issue 24's per-component
// split). Over every valid sample of the session, the decoded model is
// compared with the input it explains, part by part:
//  - diffuse: K_d ⊙ S (the fitted albedo's Lambert term) against the separated
//    diffuse light, which the albedo fit and the diffuse model answer for;
//  - specular: the fitted lobe against the separated specular light, which
//    the lobe fit and the specular model answer for;
//  - model: their sum against the input, the figure the residual starts from
//    (model-only's PSNR).
// The container's own PSNR (model + coded residual against the input) then
// measures the residual coding; its distance from the model's is what the
// residual bought.
#pragma once

#include <cstdint>

#include "common/core/result.h"
#include "encoder/core/residual_blocks.h"
#include "encoder/core/session_sampling.h"

namespace wtex::encoder {

struct ModelSplit {
  double model_psnr_db = 0;
  double diffuse_psnr_db = 0;
  double specular_psnr_db = 0;
  uint64_t values = 0;  // valid samples × 3 channels
};

// `ctx` holds the decoded albedo and lobe (ctx.content is not read).
Result<ModelSplit> score_model_split(const SampledSession& s, const ResidualContext& ctx, int threads);

}  // namespace wtex::encoder
