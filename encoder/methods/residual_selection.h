// Stages "residual+transform" and "select" of the two wavelet methods
// (wavelet-texture on the residual, image-based on the input itself): the
// magnitude histogram of every block, then the budget solver the budget
// calls for (encoder/budget/), then the finished file.
#pragma once

#include <functional>
#include <string>

#include "encoder/core/block_transform.h"
#include "encoder/core/encode_options.h"
#include "encoder/core/method.h"
#include "encoder/core/residual_blocks.h"

namespace wtex::encoder {

struct ResidualJob {
  const EncodeOptions* options = nullptr;
  const PatchTransforms* transforms = nullptr;
  BlockContent content = BlockContent::Residual;
  // Whether the compact byte split may re-code the albedo at other steps
  // (false: one candidate, the parameters as given).
  bool has_albedo = true;
  // What paper storage's fixed bytes hold, for its "impossible budget" message.
  std::string fixed_sections;
  // The parameter sections at an albedo step (the byte split's candidates).
  std::function<Result<ContainerParts>(float albedo_step)> code_parameters;
};

Result<BuiltContainer> select_residual_coefficients(const StageContext& ctx, const ResidualJob& job,
                                                    ContainerParts parts);

}  // namespace wtex::encoder
