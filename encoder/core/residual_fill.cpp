#include "encoder/core/residual_fill.h"

#include <algorithm>

#include "encoder/core/atlas.h"

namespace wtex::encoder {

namespace {

// Fills the gaps of one line (n samples, stride s) in place. Returns false
// when the line has no present sample at all.
bool fill_line(float* v, uint8_t* present, size_t n, size_t stride, bool periodic) {
  // Kept per thread: a line is filled per texel, channel and pass, millions
  // of times per encode, and an allocation each time cost more than the fill.
  thread_local std::vector<size_t> known;
  known.clear();
  for (size_t i = 0; i < n; ++i)
    if (present[i * stride]) known.push_back(i);
  if (known.empty()) return false;
  if (known.size() == n) return true;
  if (known.size() == 1) {
    for (size_t i = 0; i < n; ++i) {
      v[i * stride] = v[known[0] * stride];
      present[i * stride] = 1;
    }
    return true;
  }
  // Interior gaps: linear between neighbours.
  for (size_t k = 0; k + 1 < known.size(); ++k) {
    const size_t a = known[k], b = known[k + 1];
    const float va = v[a * stride], vb = v[b * stride];
    for (size_t i = a + 1; i < b; ++i) {
      const float t = static_cast<float>(i - a) / static_cast<float>(b - a);  // b > a
      v[i * stride] = va + t * (vb - va);
      present[i * stride] = 1;
    }
  }
  const size_t first = known.front(), last = known.back();
  if (periodic) {
    // The gap that wraps from the last known sample to the first.
    const size_t gap = n - last + first;  // distance from last to first going forward
    const float va = v[last * stride], vb = v[first * stride];
    for (size_t d = 1; d < gap; ++d) {
      const size_t i = (last + d) % n;
      const float t = static_cast<float>(d) / static_cast<float>(gap);  // gap >= 2 here
      v[i * stride] = va + t * (vb - va);
      present[i * stride] = 1;
    }
  } else {
    for (size_t i = 0; i < first; ++i) {
      v[i * stride] = v[first * stride];
      present[i * stride] = 1;
    }
    for (size_t i = last + 1; i < n; ++i) {
      v[i * stride] = v[last * stride];
      present[i * stride] = 1;
    }
  }
  return true;
}

}  // namespace

void fill_sampling_gaps(float* values, std::vector<uint8_t>& present, const std::vector<size_t>& axis_sizes,
                        const std::vector<bool>& periodic) {
  size_t total = 1;
  for (size_t s : axis_sizes) total *= s;
  bool any = false;
  for (size_t i = 0; i < total; ++i) any |= present[i] != 0;
  if (!any) {
    std::fill(values, values + total, 0.0f);
    return;
  }
  const size_t rank = axis_sizes.size();
  for (size_t a = 0; a < rank; ++a) {
    const size_t n = axis_sizes[a];
    size_t stride = 1;
    for (size_t b = a + 1; b < rank; ++b) stride *= axis_sizes[b];
    const size_t outer = total / (n * stride);  // n, stride >= 1
    for (size_t o = 0; o < outer; ++o)
      for (size_t in = 0; in < stride; ++in) {
        const size_t base = o * n * stride + in;
        fill_line(values + base, present.data() + base, n, stride, periodic[a]);
      }
  }
  for (size_t i = 0; i < total; ++i)
    if (!present[i]) values[i] = 0.0f;
}

void mirror_unused_half(float* block, int m, size_t grid) {
  for (int x = 0; x < m; ++x)
    for (int y = 0; y < m; ++y) {
      if (texel_in_triangle(x, y, m)) continue;
      const glm::ivec2 src = mirror_texel(x, y, m);
      const float* from = block + (static_cast<size_t>(src.x) * m + src.y) * grid;
      float* to = block + (static_cast<size_t>(x) * m + y) * grid;
      std::copy(from, from + grid, to);
    }
}

}  // namespace wtex::encoder
