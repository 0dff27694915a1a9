// Decoding one coefficient block of a container back to its residual tensor
// [x][y][samples…] at the original (unpadded) shape.
#pragma once

#include <cstdint>
#include <vector>

#include "common/container/coefficients_section.h"
#include "common/core/result.h"
#include "common/tensor/tensor.h"
#include "common/wavelet/transform_spec.h"
#include "common/wavelet/filters.h"

namespace wtex::decode {

class BlockDecoder {
 public:
  // Reconstructs the transform from the section's axis records and its
  // decomposition (Mallat or separable).
  // Unsupported when the axes mix wavelets or name one this build lacks.
  static Result<BlockDecoder> make(const container::CoefficientsView& view);
  // The decoder of a face whose patch side m is below the section's (an
  // atlas with mixed sizes, docs/container.md §2.3): spatial shape m x m,
  // spatial levels min(section levels, log2 m). InvalidArgument unless m is
  // a power of two in 2..the section's side and the spatial axes are unpadded.
  Result<BlockDecoder> with_patch_side(uint32_t m) const;

  const wavelet::TransformSpec& spec() const { return spec_; }
  const Shape& padded_shape() const { return padded_; }
  wavelet::Wavelet wavelet() const { return wavelet_; }
  size_t original_elements() const { return element_count(spec_.shape); }

  // Residual of block index b (0..block_count-1). `fraction` in (0, 1]
  // decodes only that leading share of the block's entries (they are
  // stored largest first, so a prefix is a coarser approximation).
  Result<Tensor<float>> decode(const container::CoefficientsView& view, size_t block, double fraction = 1.0) const;

  // The dense coefficient tensor of a block (padded shape), before the inverse.
  Tensor<float> coefficients(const container::CoefficientsView& view, size_t block, double fraction = 1.0) const;

 private:
  wavelet::TransformSpec spec_;
  wavelet::Wavelet wavelet_ = wavelet::Wavelet::Db2;
  Shape padded_;
};

// Spatial levels of a patch of side m in a section of side section_side
// whose spatial axes have section_levels: min(section_levels, log2 m), the
// encoder's rule (encoder/core/block_transform.h). InvalidArgument unless m
// is a power of two in 2..section_side.
Result<int> patch_side_levels(int section_levels, uint32_t section_side, uint32_t m);

// Entries a budget fraction keeps of a block with `count` entries: at least
// one when fraction > 0 and count > 0, never more than count.
uint32_t budget_entry_count(uint32_t count, double fraction);

}  // namespace wtex::decode
