// Per-view synthesis weights of the sampling axes for blocks stored with the
// separable decomposition (Vulkan-free, so tests can check it on the CPU).
//
// A separable block transform is (2-D Mallat over x, y) ⊗ (Mallat over the
// sampling axes). The residual at grid point g is therefore
//   R(x, y, g) = IDWT2[ Σ_s W⁻¹_samples[g, s] · C(·, ·, s) ](x, y),
// and a view blended over grid points g with weights w_g needs only the one
// row  r[s] = Σ_g w_g W⁻¹_samples[g, s]  (one float per padded sample
// index): the GPU scales every entry by r[its sample] (O(entries)) and runs
// one m×m inverse per patch. The transform is orthonormal, so row g of the
// inverse is the forward transform of the unit impulse at g.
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

class SampleSynthesis {
 public:
  // InvalidArgument unless the section uses the separable decomposition;
  // Unsupported for mixed or unknown wavelets; InvalidData when x and y are
  // not unpadded axes of patch_size.
  static Result<SampleSynthesis> make(const container::CoefficientsView& view, uint32_t patch_size);

  uint32_t sample_count() const { return sample_count_; }  // padded product of the sampling-axis lengths
  uint32_t grid_size() const { return grid_size_; }        // original sampling-grid points
  int levels_x() const { return levels_x_; }
  int levels_y() const { return levels_y_; }
  wavelet::Wavelet wavelet() const { return wavelet_; }
  // r[s] for a view blended over `weights` (flat grid indices over the
  // original sampling lengths). Rows are cached per grid point.
  Result<std::vector<float>> view_row(const std::vector<decode::GridWeight>& weights);

 private:
  const std::vector<double>& row_for(uint32_t grid_index);
  Shape padded_samples_;    // padded sampling-axis lengths (empty for rank 2)
  Shape original_samples_;  // their original lengths
  std::vector<int> sample_levels_;
  wavelet::Wavelet wavelet_ = wavelet::Wavelet::Db2;
  int levels_x_ = 0, levels_y_ = 0;
  uint32_t sample_count_ = 1;
  uint32_t grid_size_ = 1;
  std::map<uint32_t, std::vector<double>> cache_;
};

}  // namespace wtex::runtime
