// The fast n-D periodized DWT. Same coefficients and layout as
// dwt_reference.h (tested to agree), computed block by block:
//  - cache blocking: a block (e.g. one 16x16x64 patch tensor) goes through all
//    its levels and axes before the next block is touched;
//  - vectorizable inner loops: a pass along a non-contiguous axis filters W
//    whole rows at once (W = the contiguous extent), a pass along the
//    contiguous axis splits the line into even/odd halves so the filter reads
//    unit-stride; filter lengths are template parameters so taps unroll;
//  - threads: independent blocks are spread over wtex::parallel_for, each
//    worker owning its scratch buffers (no per-line allocation). With fewer
//    blocks than threads and big blocks (>= 2^18 elements, e.g. the paper's
//    rank-6 BRDF tensor), the lines of each pass are split over the threads
//    instead.
#pragma once

#include <span>

#include "common/core/result.h"
#include "common/tensor/tensor.h"
#include "common/wavelet/filters.h"

namespace wtex::wavelet {

// "Batch of blocks" form: `data` holds `batch` C-ordered blocks of
// `block_shape` back to back (a tensor of shape (batch, block_shape...)), all
// transformed with block_levels (one entry per block axis). threads <= 0:
// wtex::default_thread_count().
template <typename T>
Status forward_blocks(T* data, size_t batch, const Shape& block_shape, std::span<const int> block_levels,
                      Wavelet wavelet, int threads = 0);
template <typename T>
Status inverse_blocks(T* data, size_t batch, const Shape& block_shape, std::span<const int> block_levels,
                      Wavelet wavelet, int threads = 0);

// General form: any C-ordered tensor, levels per axis (0 = untransformed).
// Leading untransformed axes become the batch; with none, the whole tensor is
// one block.
template <typename T>
Status forward_fast(T* data, const Shape& shape, std::span<const int> levels, Wavelet wavelet, int threads = 0);
template <typename T>
Status inverse_fast(T* data, const Shape& shape, std::span<const int> levels, Wavelet wavelet, int threads = 0);

}  // namespace wtex::wavelet
