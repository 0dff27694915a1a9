// CPU emulation of float16 coefficients at decode: a copy of a container
// whose every residual coefficient is the float32 value rounded to the
// nearest IEEE binary16 (round to nearest even; magnitudes that would round to Inf
// are clamped to the largest finite half and counted). Decoding that
// copy with the CPU reference (wtex-eval) gives the PSNR a float16 decode
// would give; it says nothing about float16 speed.
#pragma once

#include <cstdint>
#include <filesystem>

#include "common/core/result.h"

namespace wtex::bench {

// Nearest binary16 value of v, as float. Values IEEE rounding would send to
// Inf (|v| >= 65520) give ±65504 and set *clamped (when given). NaN stays NaN.
float round_to_float16(float v, bool* clamped = nullptr);

struct Float16CopyStats {
  uint64_t coefficients = 0;
  uint64_t clamped = 0;       // beyond the half range, clamped to ±65504
  uint64_t flushed_zero = 0;  // non-zero values that became 0 (below half's subnormals)
  double max_abs_error = 0;
};

// Reads `input`, writes `output` (atomically) with Float32 coefficient
// entries holding the rounded values. InvalidArgument when the container has
// no coefficients section.
Result<Float16CopyStats> write_float16_copy(const std::filesystem::path& input, const std::filesystem::path& output);

}  // namespace wtex::bench
