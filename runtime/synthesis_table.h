// The per-view synthesis table the residual decode contracts against
// (Vulkan-free, so tests can check it on the CPU).
//
// The block transform is the n-D periodized DWT of common/wavelet in its
// Mallat (wavedecn) layout. With several transformed axes at different levels
// that operator is not a tensor product of 1-D operators, so the table is
// built from whole n-D rows: the transform is orthonormal, so row (x, y, s)
// of the inverse is the forward transform of the unit impulse at (x, y, s).
// For one grid sample s it gives, for every coefficient c, the m×m patch a
// unit coefficient at c adds to sample s; a view blends those over its
// interpolation weights.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "common/container/coefficients_section.h"
#include "common/core/result.h"
#include "common/decode/view_interpolation.h"
#include "common/tensor/tensor.h"
#include "common/wavelet/filters.h"

namespace wtex::runtime {

class SynthesisTable {
 public:
  // Unsupported for mixed or unknown wavelets; InvalidData when the x and y
  // axes are not patch_size long before padding.
  static Result<SynthesisTable> make(const container::CoefficientsView& view, uint32_t patch_size);

  uint32_t patch_size() const { return m_; }
  uint64_t coefficient_count() const { return coefficient_count_; }  // padded elements of one block
  uint32_t grid_size() const { return grid_size_; }                   // original sampling-grid points
  // table[c * m*m + (x*m + y)] for a view blended over `weights` (flat grid
  // indices over the original sampling lengths). Rows are cached per grid point.
  Result<std::vector<float>> view_table(const std::vector<decode::GridWeight>& weights);

 private:
  const std::vector<double>& rows_for(uint32_t grid_index);
  uint32_t m_ = 0;
  Shape padded_;
  Shape original_;
  std::vector<int> levels_;
  wavelet::Wavelet wavelet_ = wavelet::Wavelet::Db2;
  uint64_t coefficient_count_ = 0;
  uint32_t grid_size_ = 1;
  std::map<uint32_t, std::vector<double>> cache_;
};

}  // namespace wtex::runtime
