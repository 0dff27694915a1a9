// Padding of non-periodic axes up to the length a TransformSpec needs, and
// the crop that undoes it after the inverse transform.
#pragma once

#include "common/tensor/tensor.h"
#include "common/wavelet/transform_spec.h"

namespace wtex::wavelet {

// x.shape() must equal spec.shape; the result has padded_shape(spec).
template <typename T>
Tensor<T> pad_to_spec(const Tensor<T>& x, const TransformSpec& spec);

// Keeps the leading spec.shape part of each axis of a padded tensor.
template <typename T>
Tensor<T> crop_to_spec(const Tensor<T>& padded, const TransformSpec& spec);

}  // namespace wtex::wavelet
