// Faces of different patch sides in one coefficient section (an atlas with
// mixed sizes, docs/container.md §2.3): each face's block is its own side's
// transform placed in the section's largest-side index layout, and the CPU
// decoders invert it per side, whole (BlockDecoder) and at a point
// (PointDecoder).
#include <bit>
#include <random>

#include <gtest/gtest.h>

#include "common/container/atlas_section.h"
#include "common/decode/block_decoder.h"
#include "common/decode/patch_sides.h"
#include "common/decode/point_decoder.h"
#include "common/wavelet/dwt.h"

namespace {
using namespace wtex;

// Section side 8 with 3 spatial levels over a periodic axis of 12 views;
// face 0 is 8x8, face 1 4x4 (2 spatial levels), face 2 2x2 (1 level).
const std::vector<uint32_t> kSides = {8, 4, 2};
const std::vector<container::CoefficientAxis> kAxes = {
    {8, 8, 3, container::WaveletId::Db2, true, container::PaddingMode::None},
    {8, 8, 3, container::WaveletId::Db2, true, container::PaddingMode::None},
    {12, 12, 2, container::WaveletId::Db2, true, container::PaddingMode::None}};

struct MixedSection {
  std::vector<uint8_t> bytes;
  container::CoefficientsView view;
  container::AtlasLayout atlas;
  std::vector<Tensor<float>> residuals;  // per face, (m, m, 12)
};

MixedSection mixed_section() {
  MixedSection s;
  container::CoefficientSet set;
  set.encoding = container::EntryEncoding::Float32;
  set.channels = 1;
  set.decomposition = container::BlockDecomposition::Separable;
  set.axes = kAxes;
  const auto layout = container::make_index_layout(set.axes).value();
  std::mt19937 rng(5);
  std::normal_distribution<float> n(0.0f, 1.0f);
  for (uint32_t f = 0; f < kSides.size(); ++f) {
    const uint32_t m = kSides[f];
    const int spatial = std::min(3, std::countr_zero(m));
    wavelet::TransformSpec spec{{m, m, 12}, {spatial, spatial, 2}, {true, true, true}, wavelet::Padding::Zero};
    spec.decomposition = wavelet::Decomposition::Separable;
    Tensor<float> x(spec.shape);
    for (size_t i = 0; i < x.size(); ++i) x[i] = n(rng);
    auto c = wavelet::forward(x, spec, wavelet::Wavelet::Db2).value();
    container::CoefficientBlock b;
    b.face = f;
    for (size_t i = 0; i < c.size(); ++i) {
      if (c[i] == 0.0f) continue;
      b.indices.push_back(container::pack_index(layout, uint32_t(i / (m * 12)), uint32_t((i / 12) % m), uint32_t(i % 12)));
      b.values.push_back(c[i]);
    }
    set.blocks.push_back(b);
    s.residuals.push_back(std::move(x));
  }
  s.bytes = container::serialize_coefficients(set).value();
  s.view = container::parse_coefficients(s.bytes, "test").value();
  container::AtlasLayout base;
  base.width = 16;
  base.height = 8;
  base.origins = {{0, 0}, {8, 0}, {12, 0}};
  base.face_flags = {0, 0, 0};
  s.atlas = container::atlas_with_sides(base, kSides).value();
  return s;
}

float max_error(const Tensor<float>& a, const Tensor<float>& b) {
  float e = 0;
  for (size_t i = 0; i < a.size(); ++i) e = std::max(e, std::abs(a[i] - b[i]));
  return e;
}

TEST(MixedSideDecode, BlockDecoderInvertsEachSide) {
  const MixedSection s = mixed_section();
  auto section = decode::BlockDecoder::make(s.view);
  ASSERT_TRUE(section.ok()) << section.error().message();
  auto per_side = decode::PatchSideDecoders<decode::BlockDecoder>::make(*section, s.atlas);
  ASSERT_TRUE(per_side.ok()) << per_side.error().message();
  for (size_t f = 0; f < kSides.size(); ++f) {
    auto r = per_side->for_face(f).decode(s.view, f);
    ASSERT_TRUE(r.ok()) << r.error().message();
    ASSERT_EQ(r->shape(), s.residuals[f].shape()) << "face " << f;
    EXPECT_LT(max_error(*r, s.residuals[f]), 1e-5f) << "face " << f;
  }
  // Only powers of two up to the section's side have a decoder.
  EXPECT_FALSE(section->with_patch_side(3).ok());
  EXPECT_FALSE(section->with_patch_side(16).ok());
}

TEST(MixedSideDecode, PointDecoderMatchesTheBlockAtAGridPoint) {
  const MixedSection s = mixed_section();
  auto section = decode::PointDecoder::make(s.view);
  ASSERT_TRUE(section.ok()) << section.error().message();
  auto per_side = decode::PatchSideDecoders<decode::PointDecoder>::make(*section, s.atlas);
  ASSERT_TRUE(per_side.ok()) << per_side.error().message();
  for (size_t f = 0; f < kSides.size(); ++f) {
    const decode::PointDecoder& d = per_side->for_face(f);
    const auto rows = d.rows_at_grid({7}).value();
    auto plane = d.decode(s.view, f, rows);
    ASSERT_TRUE(plane.ok()) << plane.error().message();
    const uint32_t m = kSides[f];
    ASSERT_EQ(plane->shape(), (Shape{m, m}));
    float e = 0;
    for (uint32_t x = 0; x < m; ++x)
      for (uint32_t y = 0; y < m; ++y)
        e = std::max(e, std::abs((*plane)[size_t{x} * m + y] - s.residuals[f][(size_t{x} * m + y) * 12 + 7]));
    EXPECT_LT(e, 1e-5f) << "face " << f;
  }
}

}  // namespace
