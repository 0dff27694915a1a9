// Whole-tensor entry points: pad (per TransformSpec), transform, and the
// inverse that crops back to the original shape. The in-place kernels live in
// dwt_reference.h (plain) and dwt_fast.h (blocked, vectorized, threaded).
#pragma once

#include "common/core/result.h"
#include "common/tensor/tensor.h"
#include "common/wavelet/filters.h"
#include "common/wavelet/transform_spec.h"

namespace wtex::wavelet {

enum class Implementation { Reference, Fast };

// x.shape() must equal spec.shape. Returns coefficients of padded_shape(spec).
template <typename T>
Result<Tensor<T>> forward(const Tensor<T>& x, const TransformSpec& spec, Wavelet wavelet,
                          Implementation impl = Implementation::Fast, int threads = 0);

// coeffs.shape() must equal padded_shape(spec). Returns spec.shape.
template <typename T>
Result<Tensor<T>> inverse(const Tensor<T>& coeffs, const TransformSpec& spec, Wavelet wavelet,
                          Implementation impl = Implementation::Fast, int threads = 0);

// The same, transforming `x` in its own memory when no axis needs padding
// (or cropping): a large block is then never copied.
template <typename T>
Result<Tensor<T>> forward(Tensor<T>&& x, const TransformSpec& spec, Wavelet wavelet,
                          Implementation impl = Implementation::Fast, int threads = 0);
template <typename T>
Result<Tensor<T>> inverse(Tensor<T>&& coeffs, const TransformSpec& spec, Wavelet wavelet,
                          Implementation impl = Implementation::Fast, int threads = 0);

}  // namespace wtex::wavelet
