// The n-D wavelet transform of one residual block (x, y, sampling axes…):
// which axes, how many levels each, where padding applies, and the matching
// description stored in the container.
#pragma once

#include <vector>

#include "common/container/coefficients_section.h"
#include "common/tensor/tensor.h"
#include "common/wavelet/transform_spec.h"
#include "encoder/core/atlas.h"
#include "encoder/core/capture_grid.h"
#include "encoder/core/encode_options.h"

namespace wtex::encoder {

struct BlockTransform {
  wavelet::TransformSpec spec;   // original shape (m, m, axes…)
  wavelet::Wavelet wavelet = wavelet::Wavelet::Db2;
  Shape padded;                  // coefficient shape
  std::vector<container::CoefficientAxis> axes;  // for the container
  container::BlockDecomposition decomposition = container::BlockDecomposition::Mallat;  // for the container
  size_t original_elements() const { return element_count(spec.shape); }
  size_t padded_elements() const { return element_count(padded); }
};

// Levels per axis: the spatial axes get min(levels, log2 m); a periodic
// sampling axis gets what its factors of two allow (36 → 2), never padding;
// an open sampling axis gets min(levels, floor(log2 n)) and is padded to a
// multiple of 2^L with the chosen policy.
Result<BlockTransform> make_block_transform(int m, const CaptureGrid& grid, const TransformOptions& options);

// One transform per patch side of an atlas (docs/container.md §2.3.1). The
// largest side's describes the coefficients section; a face of a smaller
// side m transforms its own m × m × samples block, with the spatial levels
// min(levels, log2 m) that make_block_transform gives it, and its entries
// keep the section's index layout (x, y < m). The atlas must outlive it.
class PatchTransforms {
 public:
  static Result<PatchTransforms> make(const AtlasLayout& atlas, const CaptureGrid& grid,
                                      const TransformOptions& options);
  const BlockTransform& section() const { return sides_.back(); }
  // The transform of face f's side.
  const BlockTransform& for_face(size_t f) const;

 private:
  const AtlasLayout* atlas_ = nullptr;
  std::vector<BlockTransform> sides_;  // ascending side; one for an atlas of one side
};

// Forward transform of one block (values in [x][y][g] order, original
// shape). One thread by default: callers run many blocks in parallel; a
// texel session's one large block takes them all.
Result<Tensor<float>> forward_block(const BlockTransform& t, const std::vector<float>& block, int threads = 1);
// Inverse of a coefficient tensor back to the original shape.
Result<Tensor<float>> inverse_block(const BlockTransform& t, const Tensor<float>& coefficients, int threads = 1);
// The same in the block's own memory when the transform pads no axis.
Result<Tensor<float>> forward_block(const BlockTransform& t, std::vector<float>&& block, int threads = 1);
Result<Tensor<float>> inverse_block(const BlockTransform& t, Tensor<float>&& coefficients, int threads = 1);

}  // namespace wtex::encoder
