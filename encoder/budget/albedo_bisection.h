// Model-only under compact storage and --ratio R: there is no residual to
// fill the budget, so the albedo quantization step alone sets the size.
// Bisects log2(step) over 2^-14 … 1 (albedo units); the size falls as the
// step grows.
#pragma once

#include <functional>

#include "encoder/core/container_assembly.h"

namespace wtex::encoder {

struct AlbedoBisection {
  double target_bytes = 0;       // raw / R
  double ratio = 0;              // R, for messages
  double size_tolerance = 0.03;  // stop within half of it
  std::function<Result<ContainerParts>(float albedo_step)> code_parameters;
};

// The parameters closest to the target size. "impossible budget"
// (InvalidArgument) when even the coarsest step is too large. `iterations`
// counts the codings tried.
Result<ContainerParts> bisect_albedo_step(const AlbedoBisection& problem, int& iterations);

}  // namespace wtex::encoder
