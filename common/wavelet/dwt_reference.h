// The plain, obviously-correct n-D periodized DWT: one 1-D line at a time,
// gathered into a double buffer, transformed with explicit modulo indexing
// and scattered back. It is slow on purpose; the fast path (dwt_fast.h) is
// tested against it.
//
// Both work in place on a C-ordered tensor of `shape` whose axis a is
// divisible by 2^levels[a]. Coefficients use the Mallat layout described in
// docs/wavelet.md (identical to pywt.coeffs_to_array(pywt.wavedecn(...,
// mode='periodization')) when all transformed axes have the same levels).
#pragma once

#include <span>

#include "common/core/result.h"
#include "common/tensor/tensor.h"
#include "common/wavelet/filters.h"

namespace wtex::wavelet {

template <typename T>
Status forward_reference(T* data, const Shape& shape, std::span<const int> levels, Wavelet wavelet);

template <typename T>
Status inverse_reference(T* data, const Shape& shape, std::span<const int> levels, Wavelet wavelet);

// One periodized analysis step on a single line of even length n:
// lo[i] = sum_k dec_lo[k] x[(2i + F/2 - k) mod n], hi likewise with dec_hi
// (pywt's index convention, found by probing pywt.dwt with unit vectors).
void analysis_step_reference(const double* x, size_t n, const FilterBank& bank, double* lo, double* hi);
// Its transpose (= inverse, the transform being orthonormal).
void synthesis_step_reference(const double* lo, const double* hi, size_t n, const FilterBank& bank, double* x);

}  // namespace wtex::wavelet
