// Index conventions (derived in docs/wavelet.md): with scaling filter p,
// wavelet filter g[m] = (-1)^m p[F-1-m] and o = F/2 - 1, one periodized step
// on a line x of length n = 2h is
//   a[i] = sum_m p[m] x[(2i + m - o) mod n],  d[i] = sum_m g[m] x[(2i + m - o) mod n]
// and its inverse (the transpose) gives, for output 2j + r with
// s = (r + o) & 1 and u = j + ((r + o) >> 1),
//   x[2j + r] = sum_q p[2q + s] a[(u - q) mod h] + g[2q + s] d[(u - q) mod h].
#include "common/wavelet/dwt_fast.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include "common/core/parallel.h"
#include "common/wavelet/transform_spec.h"

namespace wtex::wavelet {
namespace {

inline size_t wrap(long long i, size_t n) {
  const long long m = static_cast<long long>(n);  // n >= 1 here: lengths are checked before any pass
  const long long r = i % m;
  return static_cast<size_t>(r < 0 ? r + m : r);
}

// Calls fn(offset) for every index tuple of `dims` over the axes not in
// skip_mask (skipped axes stay at 0).
template <typename Fn>
inline void for_each_offset(int rank, const size_t* dims, const size_t* strides, unsigned skip_mask, Fn&& fn) {
  size_t idx[kMaxTensorRank] = {};
  for (int a = 0; a < rank; ++a) {
    if (!((skip_mask >> a) & 1u) && dims[a] == 0) return;
  }
  while (true) {
    size_t off = 0;
    for (int a = 0; a < rank; ++a) off += idx[a] * strides[a];
    fn(off);
    int a = rank - 1;
    for (; a >= 0; --a) {
      if ((skip_mask >> a) & 1u) continue;
      if (++idx[a] < dims[a]) break;
      idx[a] = 0;
    }
    if (a < 0) return;
  }
}

template <typename T, int F>
class BlockTransformer {
  static constexpr int kHalf = F / 2;
  static constexpr int kO = F / 2 - 1;

 public:
  BlockTransformer(const FilterBank& bank, const Shape& dims, std::span<const int> levels)
      : rank_(static_cast<int>(dims.size())) {
    for (int m = 0; m < F; ++m) {
      lo_[m] = static_cast<T>(bank.rec_lo[m]);
      hi_[m] = static_cast<T>(bank.rec_hi[m]);
    }
    for (int s = 0; s < 2; ++s) {
      for (int q = 0; q < kHalf; ++q) {
        inv_lo_[s][q] = static_cast<T>(bank.rec_lo[2 * q + s]);
        inv_hi_[s][q] = static_cast<T>(bank.rec_hi[2 * q + s]);
      }
    }
    size_t count = 1, longest = 1;
    for (int a = 0; a < rank_; ++a) {
      dims_[a] = dims[a];
      levels_[a] = levels[a];
      max_level_ = std::max(max_level_, levels[a]);
      count *= dims[a];
      longest = std::max(longest, dims[a]);
    }
    size_t stride = 1;
    for (int a = rank_; a-- > 0;) {
      strides_[a] = stride;
      stride *= dims_[a];
    }
    longest_ = longest;
    own_.resize(count, longest);
  }

  // threads > 1 splits each pass's independent lines over workers (for big
  // single blocks); the default runs the block on the calling thread.
  void forward(T* block, int threads = 1) {
    for (int j = 0; j < max_level_; ++j) {
      set_region(j);
      for (int a = 0; a < rank_; ++a) {
        if (levels_[a] > j) pass(block, a, true, threads);
      }
    }
  }

  void inverse(T* block, int threads = 1) {
    for (int j = max_level_; j-- > 0;) {
      set_region(j);
      for (int a = rank_; a-- > 0;) {
        if (levels_[a] > j) pass(block, a, false, threads);
      }
    }
  }

 private:
  void set_region(int j) {
    for (int a = 0; a < rank_; ++a) region_[a] = dims_[a] >> std::min(j, levels_[a]);
  }

  // Per-worker buffers, sized once: rows for a strided pass, lines for the
  // contiguous one.
  struct Scratch {
    std::vector<T> rows, line, even, odd, out_even, out_odd;
    void resize(size_t row_elems, size_t longest) {
      rows.resize(row_elems);
      line.resize(longest + F);
      even.resize(longest / 2 + F);
      odd.resize(longest / 2 + F);
      out_even.resize(longest / 2 + F);
      out_odd.resize(longest / 2 + F);
    }
  };

  void pass(T* block, int axis, bool forward, int threads) {
    const int last = rank_ - 1;
    const size_t n = region_[axis];
    const bool contiguous = axis == last;
    const size_t stride = strides_[axis], width = region_[last];
    const unsigned skip = contiguous ? (1u << last) : ((1u << last) | (1u << axis));
    auto one = [&](size_t off, Scratch& s) {
      if (contiguous) {
        if (forward) forward_line(block + off, n, s);
        else inverse_line(block + off, n, s);
      } else {
        if (forward) forward_rows(block + off, n, stride, width, s);
        else inverse_rows(block + off, n, stride, width, s);
      }
    };
    if (threads <= 1) {
      for_each_offset(rank_, region_, strides_, skip, [&](size_t off) { one(off, own_); });
      return;
    }
    std::vector<size_t> offsets;
    for_each_offset(rank_, region_, strides_, skip, [&](size_t off) { offsets.push_back(off); });
    parallel_for(
        offsets.size(),
        [&](size_t begin, size_t end) {
          Scratch s;
          s.resize(contiguous ? 0 : n * width, longest_);
          for (size_t i = begin; i < end; ++i) one(offsets[i], s);
        },
        threads);
  }

  // n rows of `width` contiguous elements, `stride` apart, along one axis.
  void forward_rows(T* base, size_t n, size_t stride, size_t width, Scratch& s) {
    T* scratch = s.rows.data();
    for (size_t i = 0; i < n; ++i) std::memcpy(scratch + i * width, base + i * stride, width * sizeof(T));
    const size_t h = n / 2;
    for (size_t i = 0; i < h; ++i) {
      const T* src[F];
      for (int m = 0; m < F; ++m) src[m] = scratch + wrap(static_cast<long long>(2 * i) + m - kO, n) * width;
      filter_rows(src, width, base + i * stride, base + (i + h) * stride);
    }
  }

  void filter_rows(const T* const* src, size_t width, T* __restrict out_lo, T* __restrict out_hi) const {
    T lo[F], hi[F];
    const T* s[F];
    for (int m = 0; m < F; ++m) {
      lo[m] = lo_[m];
      hi[m] = hi_[m];
      s[m] = src[m];
    }
    for (size_t w = 0; w < width; ++w) {
      T a = 0, d = 0;
#pragma GCC unroll 8
      for (int m = 0; m < F; ++m) {
        const T v = s[m][w];
        a += lo[m] * v;
        d += hi[m] * v;
      }
      out_lo[w] = a;
      out_hi[w] = d;
    }
  }

  void inverse_rows(T* base, size_t n, size_t stride, size_t width, Scratch& s) {
    T* scratch = s.rows.data();
    for (size_t i = 0; i < n; ++i) std::memcpy(scratch + i * width, base + i * stride, width * sizeof(T));
    const size_t h = n / 2;
    const T* approx = scratch;
    const T* detail = scratch + h * width;
    for (size_t j = 0; j < h; ++j) {
      for (int r = 0; r < 2; ++r) {
        const int s = (r + kO) & 1;
        const long long u = static_cast<long long>(j) + ((r + kO) >> 1);
        const T* a[kHalf];
        const T* d[kHalf];
        for (int q = 0; q < kHalf; ++q) {
          const size_t k = wrap(u - q, h);
          a[q] = approx + k * width;
          d[q] = detail + k * width;
        }
        synth_rows(a, d, inv_lo_[s], inv_hi_[s], width, base + (2 * j + r) * stride);
      }
    }
  }

  static void synth_rows(const T* const* a_rows, const T* const* d_rows, const T* fl, const T* fh, size_t width,
                         T* __restrict out) {
    T lo[kHalf], hi[kHalf];
    const T* a[kHalf];
    const T* d[kHalf];
    for (int q = 0; q < kHalf; ++q) {
      lo[q] = fl[q];
      hi[q] = fh[q];
      a[q] = a_rows[q];
      d[q] = d_rows[q];
    }
    for (size_t w = 0; w < width; ++w) {
      T acc = 0;
#pragma GCC unroll 8
      for (int q = 0; q < kHalf; ++q) acc += lo[q] * a[q][w] + hi[q] * d[q][w];
      out[w] = acc;
    }
  }

  // A contiguous line: extend periodically, split even/odd samples, filter
  // with unit-stride reads and write the halves back in place.
  void forward_line(T* x, size_t n, Scratch& s) {
    const size_t h = n / 2, ext = n + F - 2;
    T* X = s.line.data();
    // X[t] = x[(t - o) mod n]; ext - o >= n because F - 2 >= F/2 - 1.
    for (size_t t = 0; t < static_cast<size_t>(kO); ++t) X[t] = x[wrap(static_cast<long long>(t) - kO, n)];
    std::memcpy(X + kO, x, n * sizeof(T));
    for (size_t t = kO + n; t < ext; ++t) X[t] = x[wrap(static_cast<long long>(t) - kO, n)];
    const size_t pairs = h + kHalf - 1;
    T* __restrict ev = s.even.data();
    T* __restrict od = s.odd.data();
    for (size_t u = 0; u < pairs; ++u) {
      ev[u] = X[2 * u];
      od[u] = X[2 * u + 1];
    }
    T lo[F], hi[F];
    for (int m = 0; m < F; ++m) {
      lo[m] = lo_[m];
      hi[m] = hi_[m];
    }
    T* __restrict out_lo = x;
    T* __restrict out_hi = x + h;
    for (size_t i = 0; i < h; ++i) {
      T a = 0, d = 0;
#pragma GCC unroll 8
      for (int q = 0; q < kHalf; ++q) {
        a += lo[2 * q] * ev[i + q] + lo[2 * q + 1] * od[i + q];
        d += hi[2 * q] * ev[i + q] + hi[2 * q + 1] * od[i + q];
      }
      out_lo[i] = a;
      out_hi[i] = d;
    }
  }

  void inverse_line(T* x, size_t n, Scratch& s) {
    const size_t h = n / 2, ext = h + F;
    constexpr int kOff = kHalf - 1;
    T* __restrict A = s.even.data();
    T* __restrict D = s.odd.data();
    // A[v] = a[(v - off) mod h], D likewise: copy the middle, wrap the ends.
    for (size_t v = 0; v < static_cast<size_t>(kOff); ++v) {
      const size_t k = wrap(static_cast<long long>(v) - kOff, h);
      A[v] = x[k];
      D[v] = x[h + k];
    }
    std::memcpy(A + kOff, x, h * sizeof(T));
    std::memcpy(D + kOff, x + h, h * sizeof(T));
    for (size_t v = kOff + h; v < ext; ++v) {
      const size_t k = wrap(static_cast<long long>(v) - kOff, h);
      A[v] = x[k];
      D[v] = x[h + k];
    }
    T fl0[kHalf], fh0[kHalf], fl1[kHalf], fh1[kHalf];
    constexpr int s0 = kO & 1, s1 = (1 + kO) & 1;
    constexpr int c0 = (kO >> 1) + kOff, c1 = ((1 + kO) >> 1) + kOff;
    for (int q = 0; q < kHalf; ++q) {
      fl0[q] = inv_lo_[s0][q];
      fh0[q] = inv_hi_[s0][q];
      fl1[q] = inv_lo_[s1][q];
      fh1[q] = inv_hi_[s1][q];
    }
    T* __restrict xe = s.out_even.data();
    T* __restrict xo = s.out_odd.data();
    for (size_t j = 0; j < h; ++j) {
      T e = 0, o = 0;
#pragma GCC unroll 8
      for (int q = 0; q < kHalf; ++q) {
        e += fl0[q] * A[j + c0 - q] + fh0[q] * D[j + c0 - q];
        o += fl1[q] * A[j + c1 - q] + fh1[q] * D[j + c1 - q];
      }
      xe[j] = e;
      xo[j] = o;
    }
    for (size_t j = 0; j < h; ++j) {
      x[2 * j] = xe[j];
      x[2 * j + 1] = xo[j];
    }
  }

  int rank_;
  int max_level_ = 0;
  size_t dims_[kMaxTensorRank] = {};
  size_t strides_[kMaxTensorRank] = {};
  size_t region_[kMaxTensorRank] = {};
  int levels_[kMaxTensorRank] = {};
  T lo_[F], hi_[F];
  T inv_lo_[2][F / 2], inv_hi_[2][F / 2];
  size_t longest_ = 1;
  Scratch own_;  // the serial path's buffers
};

template <typename T, int F>
void run_blocks(T* data, size_t batch, const Shape& block_shape, std::span<const int> levels, const FilterBank& bank,
                bool forward, int threads) {
  const size_t block_size = element_count(block_shape);
  const int workers = threads > 0 ? threads : default_thread_count();
  // Fewer blocks than workers and a block big enough to amortise thread
  // start-up (about 1 MB of floats): split each pass of a block instead.
  constexpr size_t kMinSplitBlock = size_t(1) << 18;
  if (batch < static_cast<size_t>(workers) && block_size >= kMinSplitBlock) {
    BlockTransformer<T, F> t(bank, block_shape, levels);
    for (size_t b = 0; b < batch; ++b) {
      if (forward) t.forward(data + b * block_size, workers);
      else t.inverse(data + b * block_size, workers);
    }
    return;
  }
  parallel_for(
      batch,
      [&](size_t begin, size_t end) {
        BlockTransformer<T, F> t(bank, block_shape, levels);  // one scratch set per worker
        for (size_t b = begin; b < end; ++b) {
          if (forward) t.forward(data + b * block_size);
          else t.inverse(data + b * block_size);
        }
      },
      threads);
}

template <typename T>
Status dispatch(T* data, size_t batch, const Shape& block_shape, std::span<const int> levels, Wavelet wavelet,
                bool forward, int threads) {
  WTEX_TRY(check_transform_shape(block_shape, levels));
  if (block_shape.empty() || batch == 0 || element_count(block_shape) == 0) return ok_status();
  if (std::all_of(levels.begin(), levels.end(), [](int l) { return l == 0; })) return ok_status();
  const FilterBank& bank = filter_bank(wavelet);
  switch (bank.length) {
    case 2: run_blocks<T, 2>(data, batch, block_shape, levels, bank, forward, threads); break;
    case 4: run_blocks<T, 4>(data, batch, block_shape, levels, bank, forward, threads); break;
    case 8: run_blocks<T, 8>(data, batch, block_shape, levels, bank, forward, threads); break;
    default: return make_error(ErrorCode::Unsupported, "filter length " + std::to_string(bank.length));
  }
  return ok_status();
}

template <typename T>
Status general(T* data, const Shape& shape, std::span<const int> levels, Wavelet wavelet, bool forward, int threads) {
  WTEX_TRY(check_transform_shape(shape, levels));
  size_t lead = 0, batch = 1;
  while (lead < shape.size() && levels[lead] == 0) batch *= shape[lead++];
  const Shape block(shape.begin() + static_cast<long>(lead), shape.end());
  return dispatch(data, batch, block, levels.subspan(lead), wavelet, forward, threads);
}

}  // namespace

template <typename T>
Status forward_blocks(T* data, size_t batch, const Shape& block_shape, std::span<const int> block_levels,
                      Wavelet wavelet, int threads) {
  return dispatch(data, batch, block_shape, block_levels, wavelet, true, threads);
}
template <typename T>
Status inverse_blocks(T* data, size_t batch, const Shape& block_shape, std::span<const int> block_levels,
                      Wavelet wavelet, int threads) {
  return dispatch(data, batch, block_shape, block_levels, wavelet, false, threads);
}
template <typename T>
Status forward_fast(T* data, const Shape& shape, std::span<const int> levels, Wavelet wavelet, int threads) {
  return general(data, shape, levels, wavelet, true, threads);
}
template <typename T>
Status inverse_fast(T* data, const Shape& shape, std::span<const int> levels, Wavelet wavelet, int threads) {
  return general(data, shape, levels, wavelet, false, threads);
}

#define WTEX_INSTANTIATE(T)                                                                                   \
  template Status forward_blocks<T>(T*, size_t, const Shape&, std::span<const int>, Wavelet, int);           \
  template Status inverse_blocks<T>(T*, size_t, const Shape&, std::span<const int>, Wavelet, int);           \
  template Status forward_fast<T>(T*, const Shape&, std::span<const int>, Wavelet, int);                     \
  template Status inverse_fast<T>(T*, const Shape&, std::span<const int>, Wavelet, int);
WTEX_INSTANTIATE(float)
WTEX_INSTANTIATE(double)
#undef WTEX_INSTANTIATE

}  // namespace wtex::wavelet
