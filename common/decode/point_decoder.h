// The residual of a block at any point of its sampling grid, on grid points
// and between them, in O(entries) (docs/container.md, "Decoding a point").
//
// With the separable decomposition a block's transform is a 2-D Mallat over
// the patch (x, y) ⊗ a 1-D multilevel transform along each sampling axis.
// The residual at grid index (i_1..i_n) is therefore
//   R(x, y, i) = IDWT2[ Σ_entries v_e · Π_a S_a[i_a][k_a(e)] · δ(x_e, y_e) ](x, y)
// where S_a[i][k] is axis a's 1-D synthesis matrix: the value at position i
// of the inverse transform of the unit coefficient k. Orthonormality makes
// row i the forward transform of the unit impulse at i. Between grid points
// a position blends the two bracketing rows of each axis linearly (periodic
// axes wrap, open axes clamp: view_interpolation.h), so the weights are the
// same products of blended rows: multilinear interpolation of the residual.
#pragma once

#include <cstdint>
#include <vector>

#include "common/container/coefficients_section.h"
#include "common/container/metadata_section.h"
#include "common/core/result.h"
#include "common/tensor/tensor.h"
#include "common/wavelet/filters.h"

namespace wtex::decode {

// One synthesis row per sampling axis, over the axis's padded length.
struct PointRows {
  std::vector<std::vector<float>> rows;
};

class PointDecoder {
 public:
  // InvalidArgument unless the section uses the separable decomposition;
  // Unsupported for mixed or unknown wavelets (as BlockDecoder).
  static Result<PointDecoder> make(const container::CoefficientsView& view);
  // As BlockDecoder::with_patch_side: the decoder of a face of side m.
  Result<PointDecoder> with_patch_side(uint32_t m) const;

  size_t sampling_axes() const { return padded_.size(); }
  uint32_t patch_x() const { return mx_; }
  uint32_t patch_y() const { return my_; }

  // The rows at one position per sampling axis, in the axes' value units
  // (degrees for angles). `axes` are the container's sampling axes (their
  // values locate the position); InvalidArgument when the counts differ.
  Result<PointRows> rows_at(const std::vector<container::SamplingAxis>& axes, const std::vector<double>& positions) const;
  // The rows at a grid point (one original index per axis).
  Result<PointRows> rows_at_grid(const std::vector<uint32_t>& indices) const;

  // The residual patch [x][y] (shape {mx, my}) of block `block` at the
  // point the rows describe. `fraction` as BlockDecoder::decode.
  Result<Tensor<float>> decode(const container::CoefficientsView& view, size_t block, const PointRows& rows,
                               double fraction = 1.0) const;

 private:
  const std::vector<float>& row(size_t axis, uint32_t index) const;

  wavelet::Wavelet wavelet_ = wavelet::Wavelet::Db2;
  uint32_t mx_ = 0, my_ = 0;
  int levels_x_ = 0, levels_y_ = 0;
  std::vector<uint32_t> padded_, original_;  // per sampling axis
  // rows_[a][i]: axis a's synthesis row at original index i.
  std::vector<std::vector<std::vector<float>>> rows_;
};

}  // namespace wtex::decode
