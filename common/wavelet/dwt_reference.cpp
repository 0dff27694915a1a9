#include "common/wavelet/dwt_reference.h"

#include <algorithm>
#include <vector>

#include "common/wavelet/transform_spec.h"

namespace wtex::wavelet {

namespace {
size_t wrap(long long i, size_t n) {
  const long long m = static_cast<long long>(n);  // n >= 2: callers check divisibility first
  return static_cast<size_t>(((i % m) + m) % m);
}
}  // namespace

void analysis_step_reference(const double* x, size_t n, const FilterBank& bank, double* lo, double* hi) {
  const int F = bank.length;
  for (size_t i = 0; i < n / 2; ++i) {
    double a = 0, d = 0;
    for (int k = 0; k < F; ++k) {
      const double v = x[wrap(static_cast<long long>(2 * i) + F / 2 - k, n)];
      a += bank.dec_lo[k] * v;
      d += bank.dec_hi[k] * v;
    }
    lo[i] = a;
    hi[i] = d;
  }
}

void synthesis_step_reference(const double* lo, const double* hi, size_t n, const FilterBank& bank, double* x) {
  const int F = bank.length;
  std::fill(x, x + n, 0.0);
  for (size_t i = 0; i < n / 2; ++i) {
    for (int k = 0; k < F; ++k) {
      x[wrap(static_cast<long long>(2 * i) + F / 2 - k, n)] += bank.dec_lo[k] * lo[i] + bank.dec_hi[k] * hi[i];
    }
  }
}

namespace {

// Calls fn(offset) for every element offset of the region `dims` (strides
// `strides`) with axis `skip` held at 0: the start of every line along skip.
template <typename Fn>
void for_each_line(const std::vector<size_t>& dims, const std::vector<size_t>& strides, size_t skip, Fn&& fn) {
  const size_t rank = dims.size();
  std::vector<size_t> idx(rank, 0);
  for (size_t a = 0; a < rank; ++a) {
    if (a != skip && dims[a] == 0) return;
  }
  auto advance = [&] {
    for (size_t a = rank; a-- > 0;) {
      if (a == skip) continue;
      if (++idx[a] < dims[a]) return true;
      idx[a] = 0;
    }
    return false;
  };
  do {
    size_t off = 0;
    for (size_t a = 0; a < rank; ++a) off += idx[a] * strides[a];
    fn(off);
  } while (advance());
}

template <typename T>
void one_level_pass(T* data, const std::vector<size_t>& region, const std::vector<size_t>& strides, size_t axis,
                    const FilterBank& bank, bool forward) {
  const size_t n = region[axis], h = n / 2, s = strides[axis];
  std::vector<double> line(n), lo(h), hi(h);
  for_each_line(region, strides, axis, [&](size_t off) {
    T* p = data + off;
    if (forward) {
      for (size_t i = 0; i < n; ++i) line[i] = static_cast<double>(p[i * s]);
      analysis_step_reference(line.data(), n, bank, lo.data(), hi.data());
      for (size_t i = 0; i < h; ++i) {
        p[i * s] = static_cast<T>(lo[i]);
        p[(i + h) * s] = static_cast<T>(hi[i]);
      }
    } else {
      for (size_t i = 0; i < h; ++i) {
        lo[i] = static_cast<double>(p[i * s]);
        hi[i] = static_cast<double>(p[(i + h) * s]);
      }
      synthesis_step_reference(lo.data(), hi.data(), n, bank, line.data());
      for (size_t i = 0; i < n; ++i) p[i * s] = static_cast<T>(line[i]);
    }
  });
}

// Region of the tensor still being split at level j: axis a has been halved
// min(j, levels[a]) times.
std::vector<size_t> region_at_level(const Shape& shape, std::span<const int> levels, int j) {
  std::vector<size_t> r(shape.size());
  for (size_t a = 0; a < shape.size(); ++a) r[a] = shape[a] >> std::min(j, levels[a]);
  return r;
}

template <typename T>
Status run(T* data, const Shape& shape, std::span<const int> levels, Wavelet wavelet, bool forward) {
  WTEX_TRY(check_transform_shape(shape, levels));
  if (element_count(shape) == 0) return ok_status();
  const FilterBank& bank = filter_bank(wavelet);
  const std::vector<size_t> strides = c_strides(shape);
  const int max_level = levels.empty() ? 0 : *std::max_element(levels.begin(), levels.end());
  if (forward) {
    for (int j = 0; j < max_level; ++j) {
      const auto region = region_at_level(shape, levels, j);
      for (size_t a = 0; a < shape.size(); ++a) {
        if (levels[a] > j) one_level_pass(data, region, strides, a, bank, true);
      }
    }
  } else {
    for (int j = max_level; j-- > 0;) {
      const auto region = region_at_level(shape, levels, j);
      for (size_t a = shape.size(); a-- > 0;) {
        if (levels[a] > j) one_level_pass(data, region, strides, a, bank, false);
      }
    }
  }
  return ok_status();
}

}  // namespace

template <typename T>
Status forward_reference(T* data, const Shape& shape, std::span<const int> levels, Wavelet wavelet) {
  return run(data, shape, levels, wavelet, true);
}

template <typename T>
Status inverse_reference(T* data, const Shape& shape, std::span<const int> levels, Wavelet wavelet) {
  return run(data, shape, levels, wavelet, false);
}

template Status forward_reference<float>(float*, const Shape&, std::span<const int>, Wavelet);
template Status forward_reference<double>(double*, const Shape&, std::span<const int>, Wavelet);
template Status inverse_reference<float>(float*, const Shape&, std::span<const int>, Wavelet);
template Status inverse_reference<double>(double*, const Shape&, std::span<const int>, Wavelet);

}  // namespace wtex::wavelet
