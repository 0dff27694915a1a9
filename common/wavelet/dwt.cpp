#include "common/wavelet/dwt.h"

#include "common/wavelet/dwt_fast.h"
#include "common/wavelet/dwt_reference.h"
#include "common/wavelet/padding.h"

namespace wtex::wavelet {

template <typename T>
Result<Tensor<T>> forward(const Tensor<T>& x, const TransformSpec& spec, Wavelet wavelet, Implementation impl,
                          int threads) {
  WTEX_TRY(validate_spec(spec));
  if (x.shape() != spec.shape) {
    return make_error(ErrorCode::InvalidArgument, "forward: tensor shape " + shape_to_string(x.shape()) +
                                                      " differs from the spec's " + shape_to_string(spec.shape));
  }
  Tensor<T> c = pad_to_spec(x, spec);
  for (const std::vector<int>& levels : decomposition_passes(spec.levels, spec.decomposition)) {
    if (impl == Implementation::Reference) WTEX_TRY(forward_reference(c.data(), c.shape(), levels, wavelet));
    else WTEX_TRY(forward_fast(c.data(), c.shape(), levels, wavelet, threads));
  }
  return c;
}

template <typename T>
Result<Tensor<T>> inverse(const Tensor<T>& coeffs, const TransformSpec& spec, Wavelet wavelet, Implementation impl,
                          int threads) {
  WTEX_TRY(validate_spec(spec));
  const Shape padded = padded_shape(spec);
  if (coeffs.shape() != padded) {
    return make_error(ErrorCode::InvalidArgument, "inverse: coefficient shape " + shape_to_string(coeffs.shape()) +
                                                      " differs from the spec's padded " + shape_to_string(padded));
  }
  Tensor<T> x = coeffs;
  // Separable passes commute (disjoint axes), so the order does not matter.
  for (const std::vector<int>& levels : decomposition_passes(spec.levels, spec.decomposition)) {
    if (impl == Implementation::Reference) WTEX_TRY(inverse_reference(x.data(), x.shape(), levels, wavelet));
    else WTEX_TRY(inverse_fast(x.data(), x.shape(), levels, wavelet, threads));
  }
  return crop_to_spec(x, spec);
}

template <typename T>
Result<Tensor<T>> forward(Tensor<T>&& x, const TransformSpec& spec, Wavelet wavelet, Implementation impl, int threads) {
  WTEX_TRY(validate_spec(spec));
  if (padded_shape(spec) != spec.shape || x.shape() != spec.shape) return forward(static_cast<const Tensor<T>&>(x), spec, wavelet, impl, threads);
  Tensor<T> c = std::move(x);
  for (const std::vector<int>& levels : decomposition_passes(spec.levels, spec.decomposition)) {
    if (impl == Implementation::Reference) WTEX_TRY(forward_reference(c.data(), c.shape(), levels, wavelet));
    else WTEX_TRY(forward_fast(c.data(), c.shape(), levels, wavelet, threads));
  }
  return c;
}

template <typename T>
Result<Tensor<T>> inverse(Tensor<T>&& coeffs, const TransformSpec& spec, Wavelet wavelet, Implementation impl,
                          int threads) {
  WTEX_TRY(validate_spec(spec));
  if (padded_shape(spec) != spec.shape || coeffs.shape() != spec.shape)
    return inverse(static_cast<const Tensor<T>&>(coeffs), spec, wavelet, impl, threads);
  Tensor<T> x = std::move(coeffs);
  for (const std::vector<int>& levels : decomposition_passes(spec.levels, spec.decomposition)) {
    if (impl == Implementation::Reference) WTEX_TRY(inverse_reference(x.data(), x.shape(), levels, wavelet));
    else WTEX_TRY(inverse_fast(x.data(), x.shape(), levels, wavelet, threads));
  }
  return x;
}

template Result<Tensor<float>> forward(const Tensor<float>&, const TransformSpec&, Wavelet, Implementation, int);
template Result<Tensor<double>> forward(const Tensor<double>&, const TransformSpec&, Wavelet, Implementation, int);
template Result<Tensor<float>> inverse(const Tensor<float>&, const TransformSpec&, Wavelet, Implementation, int);
template Result<Tensor<double>> inverse(const Tensor<double>&, const TransformSpec&, Wavelet, Implementation, int);

template Result<Tensor<float>> forward(Tensor<float>&&, const TransformSpec&, Wavelet, Implementation, int);
template Result<Tensor<double>> forward(Tensor<double>&&, const TransformSpec&, Wavelet, Implementation, int);
template Result<Tensor<float>> inverse(Tensor<float>&&, const TransformSpec&, Wavelet, Implementation, int);
template Result<Tensor<double>> inverse(Tensor<double>&&, const TransformSpec&, Wavelet, Implementation, int);

}  // namespace wtex::wavelet
