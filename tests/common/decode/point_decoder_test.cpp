// PointDecoder: the residual at a grid point and between grid points, in
// O(entries), against the full block decode (BlockDecoder) blended with the
// multilinear interpolation weights of view_interpolation.h, on 1-, 2- and
// 3-axis separable blocks with periodic and padded open axes.
#include <gtest/gtest.h>

#include <random>

#include "common/decode/block_decoder.h"
#include "common/decode/point_decoder.h"
#include "common/decode/view_interpolation.h"
#include "common/wavelet/dwt.h"

namespace wtex::decode {
namespace {

struct Axis {
  container::SamplingAxis meta;
  uint32_t padded = 0;
  int levels = 0;
};

// A periodic 12-step azimuth, an open 5-value zenith padded to 8, an open
// 3-value axis padded to 4.
std::vector<Axis> axes(size_t n) {
  std::vector<Axis> all = {
      {{"light_azimuth", "deg", true, {0, 30, 60, 90, 120, 150, 180, 210, 240, 270, 300, 330}}, 12, 2},
      {{"light_zenith", "deg", false, {10, 20, 35, 50, 80}}, 8, 2},
      {{"view_zenith", "deg", false, {0, 15, 60}}, 4, 1}};
  all.resize(n);
  return all;
}

// The serialized separable coefficients of one random 8x8 block over
// `sampling` (every coefficient kept), and its section view.
struct Section {
  std::vector<uint8_t> bytes;
  container::CoefficientsView view;
};

Section random_block(const std::vector<Axis>& sampling, container::BlockDecomposition d, uint32_t seed) {
  wavelet::TransformSpec spec{{8, 8}, {3, 3}, {true, true}, wavelet::Padding::Zero};
  std::vector<container::CoefficientAxis> caxes = {{8, 8, 3, container::WaveletId::Db2, true, container::PaddingMode::None},
                                                   {8, 8, 3, container::WaveletId::Db2, true, container::PaddingMode::None}};
  for (const Axis& a : sampling) {
    spec.shape.push_back(a.meta.values.size());
    spec.levels.push_back(a.levels);
    spec.periodic.push_back(a.meta.periodic);
    const bool padded = a.padded != a.meta.values.size();
    caxes.push_back({a.padded, static_cast<uint32_t>(a.meta.values.size()), static_cast<uint8_t>(a.levels),
                     container::WaveletId::Db2, a.meta.periodic,
                     padded ? container::PaddingMode::Zero : container::PaddingMode::None});
  }
  spec.decomposition = d == container::BlockDecomposition::Separable ? wavelet::Decomposition::Separable
                                                                     : wavelet::Decomposition::Mallat;
  Tensor<float> x(spec.shape);
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.0f, 1.0f);
  for (size_t i = 0; i < x.size(); ++i) x[i] = n(rng);
  const Tensor<float> c = wavelet::forward(x, spec, wavelet::Wavelet::Db2).value();
  container::CoefficientSet set;
  set.encoding = container::EntryEncoding::Float32;
  set.channels = 1;
  set.decomposition = d;
  set.axes = caxes;
  const auto layout = container::make_index_layout(set.axes).value();
  const size_t samples = c.size() / 64;
  container::CoefficientBlock b;
  for (size_t i = 0; i < c.size(); ++i) {
    if (c[i] == 0.0f) continue;
    b.indices.push_back(container::pack_index(layout, uint32_t(i / (8 * samples)), uint32_t((i / samples) % 8),
                                              uint32_t(i % samples)));
    b.values.push_back(c[i]);
  }
  set.blocks.push_back(b);
  Section s;
  s.bytes = container::serialize_coefficients(set).value();
  s.view = container::parse_coefficients(s.bytes, "test").value();
  return s;
}

// The reference: the whole block decoded, blended over the grid points.
Tensor<float> blended_reference(const Section& s, const std::vector<container::SamplingAxis>& meta,
                                const std::vector<double>& at) {
  const Tensor<float> full = BlockDecoder::make(s.view).value().decode(s.view, 0).value();
  const auto weights = interpolation_weights(meta, at).value();
  const size_t grid = full.size() / 64;
  Tensor<float> out(Shape{8, 8});
  for (const GridWeight& w : weights)
    for (size_t xy = 0; xy < 64; ++xy) out[xy] += w.weight * full[xy * grid + w.flat_index];
  return out;
}

float max_diff(const Tensor<float>& a, const Tensor<float>& b) {
  float m = 0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

void expect_agreement(size_t rank, const std::vector<std::vector<double>>& points) {
  const std::vector<Axis> ax = axes(rank);
  std::vector<container::SamplingAxis> meta;
  for (const Axis& a : ax) meta.push_back(a.meta);
  const Section s = random_block(ax, container::BlockDecomposition::Separable, 7 + static_cast<uint32_t>(rank));
  const PointDecoder d = PointDecoder::make(s.view).value();
  for (const auto& at : points) {
    SCOPED_TRACE(::testing::PrintToString(at));
    auto rows = d.rows_at(meta, at);
    ASSERT_TRUE(rows.ok()) << rows.error().message();
    auto patch = d.decode(s.view, 0, rows.value());
    ASSERT_TRUE(patch.ok()) << patch.error().message();
    EXPECT_LT(max_diff(patch.value(), blended_reference(s, meta, at)), 1e-5f);
  }
}

TEST(PointDecoder, OneAxisGridAndBetweenPointsIncludingTheWrap) {
  expect_agreement(1, {{0}, {30}, {330}, {45}, {345}, {-10}, {719}});
}

TEST(PointDecoder, TwoAxesBetweenGridPointsMatchTheBlendedResidual) {
  // Grid points; inside a cell; across the periodic wrap; beyond both ends
  // of the open axis (clamped).
  expect_agreement(2, {{60, 35}, {75, 27.5}, {345, 65}, {100, 0}, {200, 95}, {330, 80}});
}

TEST(PointDecoder, ThreeAxes) { expect_agreement(3, {{15, 12, 7.5}, {300, 50, 60}, {355, 79, 30}}); }

TEST(PointDecoder, GridIndicesGiveTheGridPoint) {
  const std::vector<Axis> ax = axes(2);
  std::vector<container::SamplingAxis> meta = {ax[0].meta, ax[1].meta};
  const Section s = random_block(ax, container::BlockDecomposition::Separable, 5);
  const PointDecoder d = PointDecoder::make(s.view).value();
  const auto by_index = d.decode(s.view, 0, d.rows_at_grid({4, 2}).value()).value();
  EXPECT_LT(max_diff(by_index, blended_reference(s, meta, {120, 35})), 1e-5f);
  EXPECT_EQ(d.rows_at_grid({12, 0}).error().code(), ErrorCode::OutOfBounds);
  EXPECT_EQ(d.rows_at_grid({1}).error().code(), ErrorCode::InvalidArgument);
}

TEST(PointDecoder, MallatBlocksAreRefused) {
  const Section s = random_block(axes(2), container::BlockDecomposition::Mallat, 3);
  auto d = PointDecoder::make(s.view);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().code(), ErrorCode::InvalidArgument);
}

}  // namespace
}  // namespace wtex::decode
