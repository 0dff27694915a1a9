#include "common/decode/point_decoder.h"

#include <string>

#include "common/decode/block_decoder.h"
#include "common/decode/view_interpolation.h"
#include "common/wavelet/dwt.h"
#include "common/wavelet/dwt_fast.h"

namespace wtex::decode {

namespace {

// Row i of the orthonormal 1-D synthesis matrix of an axis: the forward
// transform of the unit impulse at i.
std::vector<float> synthesis_row(uint32_t padded, int levels, uint32_t index, wavelet::Wavelet w) {
  std::vector<double> r(padded, 0.0);
  r[index] = 1.0;
  if (levels > 0) {
    const std::vector<int> lv{levels};
    // padded is a multiple of 2^levels (the container reader checks it).
    (void)wavelet::forward_fast(r.data(), Shape{padded}, lv, w, 1);
  }
  return std::vector<float>(r.begin(), r.end());
}

}  // namespace

Result<PointDecoder> PointDecoder::make(const container::CoefficientsView& view) {
  if (view.decomposition() != container::BlockDecomposition::Separable)
    return make_error(ErrorCode::InvalidArgument,
                      "coefficient blocks do not use the separable decomposition: a point decodes only from a full "
                      "block decode");
  auto block = BlockDecoder::make(view);
  if (!block.ok()) return block.error();
  PointDecoder d;
  d.wavelet_ = block->wavelet();
  const auto& axes = view.axes();
  d.mx_ = axes[0].length;
  d.my_ = axes[1].length;
  d.levels_x_ = axes[0].levels;
  d.levels_y_ = axes[1].levels;
  for (size_t a = 2; a < axes.size(); ++a) {
    d.padded_.push_back(axes[a].length);
    d.original_.push_back(axes[a].original_length);
    std::vector<std::vector<float>> rows;
    for (uint32_t i = 0; i < axes[a].original_length; ++i)
      rows.push_back(synthesis_row(axes[a].length, axes[a].levels, i, d.wavelet_));
    d.rows_.push_back(std::move(rows));
  }
  return d;
}

Result<PointDecoder> PointDecoder::with_patch_side(uint32_t m) const {
  auto levels = patch_side_levels(levels_x_, mx_, m);
  if (!levels) return levels.error();
  if (mx_ != my_ || levels_x_ != levels_y_)
    return make_error(ErrorCode::InvalidArgument, "coefficient blocks with non-square spatial axes have one patch side");
  PointDecoder d = *this;
  d.mx_ = d.my_ = m;
  d.levels_x_ = d.levels_y_ = *levels;
  return d;
}

const std::vector<float>& PointDecoder::row(size_t axis, uint32_t index) const { return rows_[axis][index]; }

Result<PointRows> PointDecoder::rows_at_grid(const std::vector<uint32_t>& indices) const {
  if (indices.size() != padded_.size())
    return make_error(ErrorCode::InvalidArgument, std::to_string(indices.size()) + " grid indices for " +
                                                      std::to_string(padded_.size()) + " sampling axes");
  PointRows out;
  for (size_t a = 0; a < indices.size(); ++a) {
    if (indices[a] >= original_[a])
      return make_error(ErrorCode::OutOfBounds, "grid index " + std::to_string(indices[a]) + " on sampling axis " +
                                                    std::to_string(a) + " is not below " + std::to_string(original_[a]));
    out.rows.push_back(row(a, indices[a]));
  }
  return out;
}

Result<PointRows> PointDecoder::rows_at(const std::vector<container::SamplingAxis>& axes,
                                        const std::vector<double>& positions) const {
  if (axes.size() != padded_.size() || positions.size() != padded_.size())
    return make_error(ErrorCode::InvalidArgument, std::to_string(positions.size()) + " positions and " +
                                                      std::to_string(axes.size()) + " axes for " +
                                                      std::to_string(padded_.size()) + " sampling axes");
  PointRows out;
  for (size_t a = 0; a < axes.size(); ++a) {
    if (axes[a].values.size() != original_[a])
      return make_error(ErrorCode::InvalidData, "sampling axis '" + axes[a].name + "' has " +
                                                    std::to_string(axes[a].values.size()) + " values but its blocks " +
                                                    std::to_string(original_[a]));
    auto b = bracket_on_axis(axes[a], positions[a]);
    if (!b.ok()) return b.error();
    const std::vector<float>& lo = row(a, b->lower);
    const std::vector<float>& hi = row(a, b->upper);
    std::vector<float> blended(lo.size());
    const float t = b->upper_weight;
    for (size_t k = 0; k < lo.size(); ++k) blended[k] = (1.0f - t) * lo[k] + t * hi[k];
    out.rows.push_back(std::move(blended));
  }
  return out;
}

Result<Tensor<float>> PointDecoder::decode(const container::CoefficientsView& view, size_t block,
                                           const PointRows& rows, double fraction) const {
  if (rows.rows.size() != padded_.size())
    return make_error(ErrorCode::InvalidArgument, "point rows for " + std::to_string(rows.rows.size()) +
                                                      " axes, the blocks have " + std::to_string(padded_.size()));
  Tensor<float> plane(Shape{mx_, my_});
  const container::BlockInfo b = view.block(block);
  const container::IndexLayout& layout = view.index_layout();
  const uint32_t n = budget_entry_count(b.entry_count, fraction);
  for (uint32_t k = 0; k < n; ++k) {
    const uint64_t e = b.first_entry + k;
    const container::UnpackedIndex u = container::unpack_index(layout, view.entry_index(e));
    // The sample index is row-major over the padded sampling axes (last
    // fastest); peel the axes off from the last.
    float w = 1.0f;
    uint32_t rem = u.sample;
    for (size_t a = padded_.size(); a-- > 0;) {
      w *= rows.rows[a][rem % padded_[a]];  // padded lengths >= 1 (reader-checked)
      rem /= padded_[a];
    }
    plane[static_cast<size_t>(u.x) * my_ + u.y] += view.entry_value(b, e) * w;
  }
  wavelet::TransformSpec spec;
  spec.shape = {mx_, my_};
  spec.levels = {levels_x_, levels_y_};
  spec.periodic = {true, true};
  return wavelet::inverse(plane, spec, wavelet_, wavelet::Implementation::Fast, 1);
}

}  // namespace wtex::decode
