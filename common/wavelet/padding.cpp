#include "common/wavelet/padding.h"

#include <cstring>

namespace wtex::wavelet {
namespace {

// Half-sample symmetric reflection of any integer index into [0, n), period 2n.
size_t reflect_index(long long j, size_t n) {
  const long long p = 2 * static_cast<long long>(n);
  long long m = ((j % p) + p) % p;  // n >= 1 (validated), so p >= 2
  return static_cast<size_t>(m < static_cast<long long>(n) ? m : p - 1 - m);
}

// Grows axis `axis` of `in` (current shape `shape`) to `new_len`.
template <typename T>
Tensor<T> pad_axis(const Tensor<T>& in, size_t axis, size_t new_len, Padding padding) {
  const Shape& shape = in.shape();
  const size_t n = shape[axis];
  Shape out_shape = shape;
  out_shape[axis] = new_len;
  Tensor<T> out(out_shape);
  size_t outer = 1, inner = 1;
  for (size_t a = 0; a < axis; ++a) outer *= shape[a];
  for (size_t a = axis + 1; a < shape.size(); ++a) inner *= shape[a];
  const size_t pad = new_len - n;
  for (size_t o = 0; o < outer; ++o) {
    const T* src = in.data() + o * n * inner;
    T* dst = out.data() + o * new_len * inner;
    std::memcpy(dst, src, n * inner * sizeof(T));
    if (padding == Padding::Zero) continue;  // Tensor starts zeroed
    for (size_t k = 0; k < pad; ++k) {
      // Mirror of the end (continues the signal past n-1) blended toward the
      // mirror of the start (which leads back into x[0] at the wrap).
      const T* from_end = src + reflect_index(static_cast<long long>(n) - 1 - static_cast<long long>(k), n) * inner;
      const T* from_start = src + reflect_index(static_cast<long long>(pad) - 1 - static_cast<long long>(k), n) * inner;
      const T w = static_cast<T>(k + 1) / static_cast<T>(pad + 1);  // pad + 1 >= 2
      T* row = dst + (n + k) * inner;
      for (size_t i = 0; i < inner; ++i) row[i] = (T(1) - w) * from_end[i] + w * from_start[i];
    }
  }
  return out;
}

template <typename T>
Tensor<T> crop_axis(const Tensor<T>& in, size_t axis, size_t new_len) {
  const Shape& shape = in.shape();
  const size_t n = shape[axis];
  Shape out_shape = shape;
  out_shape[axis] = new_len;
  Tensor<T> out(out_shape);
  size_t outer = 1, inner = 1;
  for (size_t a = 0; a < axis; ++a) outer *= shape[a];
  for (size_t a = axis + 1; a < shape.size(); ++a) inner *= shape[a];
  for (size_t o = 0; o < outer; ++o) {
    std::memcpy(out.data() + o * new_len * inner, in.data() + o * n * inner, new_len * inner * sizeof(T));
  }
  return out;
}

}  // namespace

template <typename T>
Tensor<T> pad_to_spec(const Tensor<T>& x, const TransformSpec& spec) {
  const Shape target = padded_shape(spec);
  Tensor<T> cur = x;
  for (size_t a = 0; a < target.size(); ++a) {
    if (target[a] != cur.shape()[a]) cur = pad_axis(cur, a, target[a], spec.padding);
  }
  return cur;
}

template <typename T>
Tensor<T> crop_to_spec(const Tensor<T>& padded, const TransformSpec& spec) {
  Tensor<T> cur = padded;
  for (size_t a = 0; a < spec.shape.size(); ++a) {
    if (spec.shape[a] != cur.shape()[a]) cur = crop_axis(cur, a, spec.shape[a]);
  }
  return cur;
}

template Tensor<float> pad_to_spec(const Tensor<float>&, const TransformSpec&);
template Tensor<double> pad_to_spec(const Tensor<double>&, const TransformSpec&);
template Tensor<float> crop_to_spec(const Tensor<float>&, const TransformSpec&);
template Tensor<double> crop_to_spec(const Tensor<double>&, const TransformSpec&);

}  // namespace wtex::wavelet
