// The container's block decomposition field: written and read back, old
// files (field 0) read as Mallat, unknown values refused; BlockDecoder
// inverts blocks of either decomposition exactly.
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "common/container/format.h"
#include "common/decode/block_decoder.h"
#include "common/wavelet/dwt.h"

namespace {
using namespace wtex;

const std::vector<container::CoefficientAxis> kAxes = {
    {8, 8, 3, container::WaveletId::Db2, true, container::PaddingMode::None},
    {8, 8, 3, container::WaveletId::Db2, true, container::PaddingMode::None},
    {12, 12, 2, container::WaveletId::Db2, true, container::PaddingMode::None},
    {6, 5, 1, container::WaveletId::Db2, false, container::PaddingMode::Zero}};

// Every coefficient of the transform of a random (8, 8, 12, 5) block as
// float32 entries of one block.
std::vector<uint8_t> full_block(container::BlockDecomposition d, Tensor<float>& original) {
  wavelet::TransformSpec spec{{8, 8, 12, 5}, {3, 3, 2, 1}, {true, true, true, false}, wavelet::Padding::Zero};
  spec.decomposition = d == container::BlockDecomposition::Separable ? wavelet::Decomposition::Separable
                                                                     : wavelet::Decomposition::Mallat;
  original = Tensor<float>(spec.shape);
  std::mt19937 rng(3);
  std::normal_distribution<float> n(0.0f, 1.0f);
  for (size_t i = 0; i < original.size(); ++i) original[i] = n(rng);
  auto c = wavelet::forward(original, spec, wavelet::Wavelet::Db2).value();  // (8, 8, 12, 6)
  container::CoefficientSet set;
  set.encoding = container::EntryEncoding::Float32;
  set.channels = 1;
  set.decomposition = d;
  set.axes = kAxes;
  auto layout = container::make_index_layout(set.axes).value();
  container::CoefficientBlock b;
  for (size_t i = 0; i < c.size(); ++i) {
    if (c[i] == 0.0f) continue;
    b.indices.push_back(container::pack_index(layout, uint32_t(i / (8 * 72)), uint32_t((i / 72) % 8), uint32_t(i % 72)));
    b.values.push_back(c[i]);
  }
  set.blocks.push_back(b);
  return container::serialize_coefficients(set).value();
}

TEST(BlockDecomposition, RoundTripsThroughTheSection) {
  Tensor<float> x;
  for (auto d : {container::BlockDecomposition::Mallat, container::BlockDecomposition::Separable}) {
    auto bytes = full_block(d, x);
    auto view = container::parse_coefficients(bytes, "test");
    ASSERT_TRUE(view.ok()) << view.error().message();
    EXPECT_EQ(view->decomposition(), d);
  }
}

TEST(BlockDecomposition, UnknownValueIsUnsupported) {
  Tensor<float> x;
  auto bytes = full_block(container::BlockDecomposition::Separable, x);
  const uint32_t bad = 7;
  std::memcpy(bytes.data() + offsetof(container::CoefficientsHeader, decomposition), &bad, 4);
  auto view = container::parse_coefficients(bytes, "test");
  ASSERT_FALSE(view.ok());
  EXPECT_EQ(view.error().code(), ErrorCode::Unsupported);
  EXPECT_NE(view.error().message().find("decomposition"), std::string::npos);
}

TEST(BlockDecomposition, FieldZeroReadsAsMallat) {
  // Files written before the field was named carry 0 in that word.
  Tensor<float> x;
  auto bytes = full_block(container::BlockDecomposition::Mallat, x);
  uint32_t word = 1;
  std::memcpy(&word, bytes.data() + offsetof(container::CoefficientsHeader, decomposition), 4);
  EXPECT_EQ(word, 0u);
  EXPECT_EQ(container::parse_coefficients(bytes, "test")->decomposition(), container::BlockDecomposition::Mallat);
}

TEST(BlockDecomposition, DecoderInvertsEitherExactly) {
  for (auto d : {container::BlockDecomposition::Mallat, container::BlockDecomposition::Separable}) {
    Tensor<float> x;
    auto bytes = full_block(d, x);
    auto view = container::parse_coefficients(bytes, "test").value();
    auto dec = decode::BlockDecoder::make(view);
    ASSERT_TRUE(dec.ok()) << dec.error().message();
    auto r = dec->decode(view, 0).value();
    ASSERT_EQ(r.shape(), x.shape());
    double err = 0;
    for (size_t i = 0; i < x.size(); ++i) err = std::max(err, double(std::abs(r[i] - x[i])));
    EXPECT_LT(err, 1e-5) << container::block_decomposition_name(d);
  }
  // Decoding with the wrong decomposition gives something else: the field matters.
  Tensor<float> x;
  auto bytes = full_block(container::BlockDecomposition::Separable, x);
  uint32_t mallat = 0;
  std::memcpy(bytes.data() + offsetof(container::CoefficientsHeader, decomposition), &mallat, 4);
  auto view = container::parse_coefficients(bytes, "test").value();
  auto r = decode::BlockDecoder::make(view)->decode(view, 0).value();
  double err = 0;
  for (size_t i = 0; i < x.size(); ++i) err = std::max(err, double(std::abs(r[i] - x[i])));
  EXPECT_GT(err, 1e-2);
}

}  // namespace
