// IEEE binary16 for the runtime's --precision fp16 decode: the CPU packs
// every coefficient to half once per budget (ResidualDecoder), and the tests
// and wtex-bench's float16 row decode the same rounded values on the CPU. Round to nearest even; a value
// whose rounding would give Inf is clamped to the largest finite half
// (±65504) and reported, so a decode never meets an Inf it did not have.
#pragma once

#include <cstdint>

#include "common/container/coefficients_section.h"

namespace wtex::container {

inline constexpr float kMaxFloat16 = 65504.0f;

// Half bits of v. |v| >= 65520 (and ±Inf) give ±65504 and set *clamped when
// given; NaN gives a quiet NaN.
uint16_t float16_bits(float v, bool* clamped = nullptr);
// Exact float value of half bits.
float float16_value(uint16_t bits);
// float16_value(float16_bits(v, clamped)).
inline float round_to_float16(float v, bool* clamped = nullptr) { return float16_value(float16_bits(v, clamped)); }

struct Float16Rounding {
  uint64_t coefficients = 0;
  uint64_t clamped = 0;       // beyond the half range, clamped to ±65504
  uint64_t flushed_zero = 0;  // non-zero values that became 0 (below half's subnormals)
  double max_abs_error = 0;   // largest |value − rounded value|
};

// The coefficients of `cv` as Float32 entries (scale 1) holding each
// dequantized value rounded to half, in the same order: what the GPU fp16
// decode sees, for a CPU reference decode of it.
CoefficientSet float16_rounded_coefficients(const CoefficientsView& cv, Float16Rounding* stats = nullptr);

}  // namespace wtex::container
