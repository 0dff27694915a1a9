#include "common/decode/block_decoder.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <optional>

#include "common/wavelet/dwt.h"

namespace wtex::decode {

uint32_t budget_entry_count(uint32_t count, double fraction) {
  if (!(fraction > 0) || count == 0) return 0;
  if (fraction >= 1.0) return count;
  const double n = std::ceil(fraction * static_cast<double>(count));
  return static_cast<uint32_t>(std::clamp(n, 1.0, static_cast<double>(count)));
}

Result<int> patch_side_levels(int section_levels, uint32_t section_side, uint32_t m) {
  if (m < 2 || m > section_side || !std::has_single_bit(m))
    return make_error(ErrorCode::InvalidArgument, "patch side " + std::to_string(m) + " is not a power of two in 2.." +
                                                      std::to_string(section_side));
  return std::min(section_levels, wavelet::max_periodic_levels(m));
}

Result<BlockDecoder> BlockDecoder::make(const container::CoefficientsView& view) {
  BlockDecoder d;
  std::optional<container::WaveletId> id;
  d.spec_.padding = wavelet::Padding::Zero;
  d.spec_.decomposition = view.decomposition() == container::BlockDecomposition::Separable
                              ? wavelet::Decomposition::Separable
                              : wavelet::Decomposition::Mallat;
  for (const container::CoefficientAxis& a : view.axes()) {
    d.spec_.shape.push_back(a.original_length);
    d.spec_.levels.push_back(a.levels);
    d.spec_.periodic.push_back(a.periodic);
    if (a.padding == container::PaddingMode::Smooth) d.spec_.padding = wavelet::Padding::Smooth;
    if (a.levels == 0) continue;
    if (id && *id != a.wavelet) return make_error(ErrorCode::Unsupported, "coefficient axes use different wavelets");
    id = a.wavelet;
  }
  switch (id.value_or(container::WaveletId::Db2)) {
    case container::WaveletId::Haar: d.wavelet_ = wavelet::Wavelet::Db1; break;
    case container::WaveletId::Db2: d.wavelet_ = wavelet::Wavelet::Db2; break;
    case container::WaveletId::Db4: d.wavelet_ = wavelet::Wavelet::Db4; break;
    default: return make_error(ErrorCode::Unsupported, "coefficient axes name no wavelet this build decodes");
  }
  WTEX_TRY(wavelet::validate_spec(d.spec_));
  d.padded_ = wavelet::padded_shape(d.spec_);
  for (size_t a = 0; a < d.padded_.size(); ++a)
    if (d.padded_[a] != view.axes()[a].length)
      return make_error(ErrorCode::InvalidData, "coefficient axis " + std::to_string(a) + " has length " +
                                                    std::to_string(view.axes()[a].length) + " but its levels and padding give " +
                                                    std::to_string(d.padded_[a]));
  return d;
}

Result<BlockDecoder> BlockDecoder::with_patch_side(uint32_t m) const {
  auto levels = patch_side_levels(spec_.levels[0], static_cast<uint32_t>(padded_[0]), m);
  if (!levels) return levels.error();
  if (padded_[0] != spec_.shape[0] || padded_[1] != spec_.shape[1] || spec_.shape[0] != spec_.shape[1])
    return make_error(ErrorCode::InvalidArgument, "coefficient blocks with padded or non-square spatial axes have one patch side");
  BlockDecoder d = *this;
  d.spec_.shape[0] = d.spec_.shape[1] = m;
  d.spec_.levels[0] = d.spec_.levels[1] = *levels;
  d.padded_[0] = d.padded_[1] = m;
  return d;
}

Tensor<float> BlockDecoder::coefficients(const container::CoefficientsView& view, size_t block, double fraction) const {
  Tensor<float> c(padded_);
  const container::BlockInfo b = view.block(block);
  const container::IndexLayout& layout = view.index_layout();
  const size_t samples = element_count(padded_) / (padded_[0] * padded_[1]);  // padded[0,1] >= 1
  const uint32_t n = budget_entry_count(b.entry_count, fraction);
  for (uint32_t k = 0; k < n; ++k) {
    const uint64_t i = b.first_entry + k;
    const container::UnpackedIndex u = container::unpack_index(layout, view.entry_index(i));
    // The reader validated every packed index against the block shape.
    c[(static_cast<size_t>(u.x) * padded_[1] + u.y) * samples + u.sample] = view.entry_value(b, i);
  }
  return c;
}

Result<Tensor<float>> BlockDecoder::decode(const container::CoefficientsView& view, size_t block, double fraction) const {
  return wavelet::inverse(coefficients(view, block, fraction), spec_, wavelet_, wavelet::Implementation::Fast, 1);
}

}  // namespace wtex::decode
