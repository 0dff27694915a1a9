#include "encoder/core/block_transform.h"

#include <algorithm>
#include <bit>

#include "common/wavelet/dwt.h"

namespace wtex::encoder {

namespace {
int floor_log2(size_t n) { return n == 0 ? 0 : static_cast<int>(std::bit_width(n)) - 1; }

container::WaveletId wavelet_id(wavelet::Wavelet w) {
  switch (w) {
    case wavelet::Wavelet::Db1: return container::WaveletId::Haar;
    case wavelet::Wavelet::Db2: return container::WaveletId::Db2;
    case wavelet::Wavelet::Db4: return container::WaveletId::Db4;
  }
  return container::WaveletId::None;
}
}  // namespace

Result<BlockTransform> make_block_transform(int m, const CaptureGrid& grid, const TransformOptions& o) {
  BlockTransform t;
  t.wavelet = o.wavelet;
  t.spec.shape = {static_cast<size_t>(m), static_cast<size_t>(m)};
  t.spec.padding = o.padding;
  t.spec.decomposition = o.decomposition;
  t.decomposition = o.decomposition == wavelet::Decomposition::Separable ? container::BlockDecomposition::Separable
                                                                         : container::BlockDecomposition::Mallat;
  const int spatial = std::min(o.levels, wavelet::max_periodic_levels(static_cast<size_t>(m)));
  t.spec.levels = {spatial, spatial};
  // The patch axes are transformed periodically at their natural length (m is
  // a power of two in practice; other m get the levels their factors allow).
  t.spec.periodic = {true, true};
  for (size_t a = 0; a < grid.axis_sizes.size(); ++a) {
    const size_t n = grid.axis_sizes[a];
    t.spec.shape.push_back(n);
    int lv = 0;
    if (n > 1) lv = grid.periodic[a] ? std::min(o.levels, wavelet::max_periodic_levels(n)) : std::min(o.levels, floor_log2(n));
    t.spec.levels.push_back(lv);
    t.spec.periodic.push_back(grid.periodic[a]);
  }
  WTEX_TRY(wavelet::validate_spec(t.spec));
  t.padded = wavelet::padded_shape(t.spec);
  for (size_t a = 0; a < t.padded.size(); ++a) {
    container::CoefficientAxis ax;
    ax.length = static_cast<uint32_t>(t.padded[a]);
    ax.original_length = static_cast<uint32_t>(t.spec.shape[a]);
    ax.levels = static_cast<uint8_t>(t.spec.levels[a]);
    ax.wavelet = ax.levels > 0 ? wavelet_id(o.wavelet) : container::WaveletId::None;
    ax.periodic = t.spec.periodic[a];
    ax.padding = (ax.periodic || ax.length == ax.original_length)
                     ? container::PaddingMode::None
                     : (o.padding == wavelet::Padding::Zero ? container::PaddingMode::Zero : container::PaddingMode::Smooth);
    t.axes.push_back(ax);
  }
  return t;
}

Result<PatchTransforms> PatchTransforms::make(const AtlasLayout& atlas, const CaptureGrid& grid,
                                              const TransformOptions& options) {
  std::vector<int> sides{atlas.patch_size};
  if (atlas.mixed()) {
    sides.assign(atlas.sides.begin(), atlas.sides.end());
    std::sort(sides.begin(), sides.end());
    sides.erase(std::unique(sides.begin(), sides.end()), sides.end());
  }
  PatchTransforms p;
  p.atlas_ = &atlas;
  for (int m : sides) {
    auto t = make_block_transform(m, grid, options);
    if (!t.ok()) return t.error();
    p.sides_.push_back(std::move(t.value()));
  }
  return p;
}

const BlockTransform& PatchTransforms::for_face(size_t f) const {
  if (sides_.size() == 1) return sides_.front();
  const size_t m = static_cast<size_t>(atlas_->side(f));
  // At most a handful of sides (2..32): a scan beats a map.
  for (const BlockTransform& t : sides_)
    if (t.spec.shape[0] == m) return t;
  return sides_.back();  // unreachable: make() built one per side the atlas has
}

Result<Tensor<float>> forward_block(const BlockTransform& t, const std::vector<float>& block, int threads) {
  Tensor<float> x(t.spec.shape, block);
  return wavelet::forward(x, t.spec, t.wavelet, wavelet::Implementation::Fast, threads);
}

Result<Tensor<float>> inverse_block(const BlockTransform& t, const Tensor<float>& coefficients, int threads) {
  return wavelet::inverse(coefficients, t.spec, t.wavelet, wavelet::Implementation::Fast, threads);
}

Result<Tensor<float>> forward_block(const BlockTransform& t, std::vector<float>&& block, int threads) {
  return wavelet::forward(Tensor<float>(t.spec.shape, std::move(block)), t.spec, t.wavelet,
                          wavelet::Implementation::Fast, threads);
}

Result<Tensor<float>> inverse_block(const BlockTransform& t, Tensor<float>&& coefficients, int threads) {
  return wavelet::inverse(std::move(coefficients), t.spec, t.wavelet, wavelet::Implementation::Fast, threads);
}

}  // namespace wtex::encoder
