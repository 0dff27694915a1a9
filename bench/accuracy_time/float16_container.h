// CPU emulation of float16 coefficients at decode: a copy of a container
// whose every residual coefficient is the float32 value rounded to the
// nearest IEEE binary16 by the rounding the runtime's fp16 path uses
// (common/container/float16.h: round to nearest even; magnitudes that would
// round to Inf are clamped to the largest finite half and counted). Decoding that
// copy with the CPU reference (wtex-eval) gives the PSNR a float16 decode
// would give; it says nothing about float16 speed.
#pragma once

#include <filesystem>

#include "common/container/float16.h"
#include "common/core/result.h"

namespace wtex::bench {

// Reads `input`, writes `output` (atomically) with Float32 coefficient
// entries holding the rounded values. InvalidArgument when the container has
// no coefficients section.
Result<container::Float16Rounding> write_float16_copy(const std::filesystem::path& input, const std::filesystem::path& output);

}  // namespace wtex::bench
