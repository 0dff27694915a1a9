// The separable decode the GPU runs (contract the sampling axes with the
// view's synthesis row, then a 2-D inverse of the m×m patch), done here on
// the CPU, must reproduce BlockDecoder's full n-D inverse of a block stored
// with the separable decomposition, at samples, blends and budgets.
#include "runtime/sample_synthesis.h"

#include <random>
#include <set>

#include <gtest/gtest.h>

#include "common/decode/block_decoder.h"
#include "tests/runtime/headless/random_block.h"
#include "common/wavelet/dwt.h"

namespace {
using namespace wtex;

using Fixture = wtex_test::RandomBlock;

// One 8x8 block over a periodic 12-sample axis and a padded 5-sample axis.
Fixture make_block(uint32_t entries, container::BlockDecomposition d) {
  return wtex_test::make_random_block(entries,
                                      {{8, 8, 3, container::WaveletId::Db2, true, container::PaddingMode::None},
                                       {8, 8, 2, container::WaveletId::Db2, true, container::PaddingMode::None},
                                       {12, 12, 2, container::WaveletId::Db2, true, container::PaddingMode::None},
                                       {6, 5, 1, container::WaveletId::Db2, false, container::PaddingMode::Zero}},
                                      d);
}

void expect_separable_decode_matches(const Fixture& f, const std::vector<decode::GridWeight>& weights,
                                     double fraction) {
  auto synth = runtime::SampleSynthesis::make(f.view, 8);
  ASSERT_TRUE(synth.ok()) << synth.error().message();
  EXPECT_EQ(synth->sample_count(), 72u);
  EXPECT_EQ(synth->grid_size(), 60u);
  auto row = synth->view_row(weights);
  ASSERT_TRUE(row.ok());
  // Step 1: contraction into the wavelet-domain patch.
  const auto info = f.view.block(0);
  const auto& il = f.view.index_layout();
  Tensor<double> patch({8, 8});
  for (uint32_t k = 0; k < decode::budget_entry_count(info.entry_count, fraction); ++k) {
    const auto u = container::unpack_index(il, f.view.entry_index(info.first_entry + k));
    patch[u.x * 8 + u.y] += f.view.entry_value(info, info.first_entry + k) * row.value()[u.sample];
  }
  // Step 2: the 2-D inverse alone.
  wavelet::TransformSpec spec2{{8, 8}, {synth->levels_x(), synth->levels_y()}, {true, true}, wavelet::Padding::Zero};
  auto out = wavelet::inverse(patch, spec2, synth->wavelet(), wavelet::Implementation::Reference, 1).value();

  auto dec = decode::BlockDecoder::make(f.view).value();
  auto ref = dec.decode(f.view, 0, fraction).value();  // [8][8][12][5]
  double max_ref = 0;
  for (int o = 0; o < 64; ++o) {
    double expect = 0;
    for (const auto& w : weights) expect += w.weight * ref[size_t(o) * 60 + w.flat_index];
    max_ref = std::max(max_ref, std::abs(expect));
    EXPECT_NEAR(out[o], expect, 1e-5) << "texel " << o;
  }
  EXPECT_GT(max_ref, 1e-3) << "the decoded block is not trivially zero";
}

TEST(SampleSynthesis, ContractThenPatchInverseMatchesBlockDecoder) {
  const Fixture f = make_block(300, container::BlockDecomposition::Separable);
  for (uint32_t g : {0u, 7u, 33u, 59u}) expect_separable_decode_matches(f, {{g, 1.0f}}, 1.0);
}

TEST(SampleSynthesis, BlendedAndBudgetedViewsMatch) {
  const Fixture f = make_block(300, container::BlockDecomposition::Separable);
  expect_separable_decode_matches(f, {{12, 0.3f}, {17, 0.7f}}, 0.25);
  expect_separable_decode_matches(f, {{55, 0.5f}, {0, 0.5f}}, 0.05);
  expect_separable_decode_matches(f, {{1, 0.25f}, {2, 0.25f}, {13, 0.25f}, {14, 0.25f}}, 0.5);
}

TEST(SampleSynthesis, RowIsSparse) {
  // The point of the factorisation: a view touches few sample coefficients.
  const Fixture f = make_block(10, container::BlockDecomposition::Separable);
  auto synth = runtime::SampleSynthesis::make(f.view, 8).value();
  auto row = synth.view_row({{30, 1.0f}}).value();
  size_t nonzero = 0;
  for (float v : row) nonzero += v != 0.0f;
  EXPECT_LT(nonzero, row.size() / 2);
  EXPECT_GT(nonzero, 0u);
}

TEST(SampleSynthesis, RejectsMallatBlocksWrongPatchAndGridIndex) {
  EXPECT_FALSE(runtime::SampleSynthesis::make(make_block(10, container::BlockDecomposition::Mallat).view, 8).ok());
  const Fixture f = make_block(10, container::BlockDecomposition::Separable);
  EXPECT_FALSE(runtime::SampleSynthesis::make(f.view, 16).ok());
  auto s = runtime::SampleSynthesis::make(f.view, 8);
  ASSERT_TRUE(s.ok());
  EXPECT_FALSE(s->view_row({{60, 1.0f}}).ok());
}

}  // namespace
