#include "runtime/synthesis_table.h"

#include <string>

#include "common/decode/block_decoder.h"
#include "common/wavelet/dwt_fast.h"

namespace wtex::runtime {

Result<SynthesisTable> SynthesisTable::make(const container::CoefficientsView& view, uint32_t patch_size) {
  SynthesisTable t;
  t.m_ = patch_size;
  // The transform comes from the same reconstruction the CPU decoder uses.
  auto decoder = decode::BlockDecoder::make(view);
  if (!decoder.ok()) return decoder.error();
  t.padded_ = decoder->padded_shape();
  t.original_ = decoder->spec().shape;
  t.levels_ = decoder->spec().levels;
  t.wavelet_ = decoder->wavelet();
  if (t.original_.size() < 2 || t.original_[0] != patch_size || t.original_[1] != patch_size)
    return make_error(ErrorCode::InvalidData, "coefficient blocks are not " + std::to_string(patch_size) + "x" +
                                                  std::to_string(patch_size) + " patches");
  t.coefficient_count_ = element_count(t.padded_);
  for (size_t a = 2; a < t.original_.size(); ++a) t.grid_size_ *= static_cast<uint32_t>(t.original_[a]);
  return t;
}

const std::vector<double>& SynthesisTable::rows_for(uint32_t grid_index) {
  auto it = cache_.find(grid_index);
  if (it != cache_.end()) return it->second;
  // Grid index over the original sampling lengths -> flat index over the padded ones.
  uint64_t rem = grid_index, padded_sample = 0, stride = 1;
  for (size_t a = original_.size(); a-- > 2;) {
    const uint64_t i = rem % original_[a];  // original lengths >= 1 (reader-checked)
    rem /= original_[a];
    padded_sample += i * stride;
    stride *= padded_[a];
  }
  const uint64_t samples = coefficient_count_ / (padded_[0] * padded_[1]);  // padded[0,1] >= m >= 1
  const uint32_t mm = m_ * m_;
  std::vector<double> rows(coefficient_count_ * mm, 0.0);
  std::vector<double> impulse(coefficient_count_);
  for (uint32_t x = 0; x < m_; ++x)
    for (uint32_t y = 0; y < m_; ++y) {
      std::fill(impulse.begin(), impulse.end(), 0.0);
      impulse[(uint64_t(x) * padded_[1] + y) * samples + padded_sample] = 1.0;
      // The forward transform of the impulse is row (x, y, s) of the
      // orthonormal inverse; padded_ is divisible by 2^levels (reader-checked).
      (void)wavelet::forward_fast(impulse.data(), padded_, levels_, wavelet_, 1);
      const uint32_t o = x * m_ + y;
      for (uint64_t c = 0; c < coefficient_count_; ++c) rows[c * mm + o] = impulse[c];
    }
  return cache_.emplace(grid_index, std::move(rows)).first->second;
}

Result<std::vector<float>> SynthesisTable::view_table(const std::vector<decode::GridWeight>& weights) {
  std::vector<double> acc(coefficient_count_ * m_ * m_, 0.0);
  for (const decode::GridWeight& w : weights) {
    if (w.flat_index >= grid_size_)
      return make_error(ErrorCode::OutOfBounds, "grid point " + std::to_string(w.flat_index) + " is not below " +
                                                    std::to_string(grid_size_));
    const std::vector<double>& r = rows_for(w.flat_index);
    for (size_t i = 0; i < acc.size(); ++i) acc[i] += w.weight * r[i];
  }
  return std::vector<float>(acc.begin(), acc.end());
}

}  // namespace wtex::runtime
