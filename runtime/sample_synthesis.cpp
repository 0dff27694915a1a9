#include "runtime/sample_synthesis.h"

#include <string>

#include "common/decode/block_decoder.h"
#include "common/wavelet/dwt_fast.h"

namespace wtex::runtime {

Result<SampleSynthesis> SampleSynthesis::make(const container::CoefficientsView& view, uint32_t patch_size) {
  if (view.decomposition() != container::BlockDecomposition::Separable)
    return make_error(ErrorCode::InvalidArgument, "coefficient blocks do not use the separable decomposition");
  // The transform comes from the same reconstruction the CPU decoder uses.
  auto decoder = decode::BlockDecoder::make(view);
  if (!decoder.ok()) return decoder.error();
  const Shape& padded = decoder->padded_shape();
  const Shape& original = decoder->spec().shape;
  if (original.size() < 2 || original[0] != patch_size || original[1] != patch_size || padded[0] != patch_size ||
      padded[1] != patch_size)
    return make_error(ErrorCode::InvalidData, "coefficient blocks are not unpadded " + std::to_string(patch_size) + "x" +
                                                  std::to_string(patch_size) + " patches");
  SampleSynthesis s;
  s.wavelet_ = decoder->wavelet();
  s.levels_x_ = decoder->spec().levels[0];
  s.levels_y_ = decoder->spec().levels[1];
  for (size_t a = 2; a < original.size(); ++a) {
    s.padded_samples_.push_back(padded[a]);
    s.original_samples_.push_back(original[a]);
    s.sample_levels_.push_back(decoder->spec().levels[a]);
    s.sample_count_ *= static_cast<uint32_t>(padded[a]);  // the index layout checked the product fits 32 bits
    s.grid_size_ *= static_cast<uint32_t>(original[a]);
  }
  return s;
}

const std::vector<double>& SampleSynthesis::row_for(uint32_t grid_index) {
  auto it = cache_.find(grid_index);
  if (it != cache_.end()) return it->second;
  // Grid index over the original sampling lengths -> flat index over the padded ones.
  uint64_t rem = grid_index, padded_sample = 0, stride = 1;
  for (size_t a = original_samples_.size(); a-- > 0;) {
    const uint64_t i = rem % original_samples_[a];  // original lengths >= 1 (reader-checked)
    rem /= original_samples_[a];
    padded_sample += i * stride;
    stride *= padded_samples_[a];
  }
  std::vector<double> row(sample_count_, 0.0);
  row[padded_sample] = 1.0;
  // Forward transform of the impulse = row g of the orthonormal inverse;
  // the padded lengths are divisible by 2^levels (reader-checked). The
  // separable decomposition transforms each sampling axis on its own
  // (transform_spec.h), so the row is their product: one pass per axis.
  // With no sampling axes the row is the single 1.
  for (size_t a = 0; a < sample_levels_.size(); ++a) {
    if (sample_levels_[a] == 0) continue;
    std::vector<int> one(sample_levels_.size(), 0);
    one[a] = sample_levels_[a];
    (void)wavelet::forward_fast(row.data(), padded_samples_, one, wavelet_, 1);
  }
  return cache_.emplace(grid_index, std::move(row)).first->second;
}

Result<std::vector<float>> SampleSynthesis::view_row(const std::vector<decode::GridWeight>& weights) {
  std::vector<double> acc(sample_count_, 0.0);
  for (const decode::GridWeight& w : weights) {
    if (w.flat_index >= grid_size_)
      return make_error(ErrorCode::OutOfBounds, "grid point " + std::to_string(w.flat_index) + " is not below " +
                                                    std::to_string(grid_size_));
    const std::vector<double>& r = row_for(w.flat_index);
    for (size_t i = 0; i < acc.size(); ++i) acc[i] += w.weight * r[i];
  }
  return std::vector<float>(acc.begin(), acc.end());
}

}  // namespace wtex::runtime
