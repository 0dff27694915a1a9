// The synthesis table (forward transforms of impulses = rows of the
// orthonormal inverse) contracted on the CPU must reproduce BlockDecoder.
#include "runtime/synthesis_table.h"

#include <random>
#include <set>

#include <gtest/gtest.h>

#include "common/decode/block_decoder.h"
#include "tests/runtime/headless/random_block.h"

namespace {
using namespace wtex;

using Fixture = wtex_test::RandomBlock;

// One 8x8 block over a periodic 12-sample axis and a padded 5-sample axis
// (different levels per axis: not a tensor product of 1-D operators).
Fixture make_block(uint32_t entries) {
  return wtex_test::make_random_block(entries,
                                      {{8, 8, 2, container::WaveletId::Db2, false, container::PaddingMode::None},
                                       {8, 8, 2, container::WaveletId::Db2, false, container::PaddingMode::None},
                                       {12, 12, 2, container::WaveletId::Db2, true, container::PaddingMode::None},
                                       {6, 5, 1, container::WaveletId::Db2, false, container::PaddingMode::Zero}},
                                      container::BlockDecomposition::Mallat);
}

void expect_table_matches(const Fixture& f, const std::vector<decode::GridWeight>& weights, double fraction) {
  auto table = runtime::SynthesisTable::make(f.view, 8);
  ASSERT_TRUE(table.ok()) << table.error().message();
  auto t = table->view_table(weights);
  ASSERT_TRUE(t.ok());
  auto dec = decode::BlockDecoder::make(f.view).value();
  auto ref = dec.decode(f.view, 0, fraction).value();  // [8][8][12][5]
  const auto info = f.view.block(0);
  const auto& il = f.view.index_layout();
  std::vector<double> out(64, 0.0);
  for (uint32_t k = 0; k < decode::budget_entry_count(info.entry_count, fraction); ++k) {
    const auto u = container::unpack_index(il, f.view.entry_index(info.first_entry + k));
    const uint64_t row = (uint64_t(u.x) * il.y_length + u.y) * il.sample_count + u.sample;
    for (int o = 0; o < 64; ++o) out[o] += f.view.entry_value(info, info.first_entry + k) * t.value()[row * 64 + o];
  }
  for (int o = 0; o < 64; ++o) {
    double expect = 0;
    for (const auto& w : weights) expect += w.weight * ref[size_t(o) * 60 + w.flat_index];
    EXPECT_NEAR(out[o], expect, 1e-4) << "texel " << o;
  }
}

TEST(SynthesisTable, MatchesBlockDecoderAtSamples) {
  const Fixture f = make_block(300);
  for (uint32_t g : {0u, 7u, 33u, 59u}) expect_table_matches(f, {{g, 1.0f}}, 1.0);
}

TEST(SynthesisTable, MatchesBlockDecoderBlendedAndBudgeted) {
  const Fixture f = make_block(300);
  expect_table_matches(f, {{12, 0.3f}, {17, 0.7f}}, 0.25);
  expect_table_matches(f, {{55, 0.5f}, {0, 0.5f}}, 0.05);
}

TEST(SynthesisTable, RejectsWrongPatchSizeAndGridIndex) {
  const Fixture f = make_block(10);
  EXPECT_FALSE(runtime::SynthesisTable::make(f.view, 16).ok());
  auto t = runtime::SynthesisTable::make(f.view, 8);
  ASSERT_TRUE(t.ok());
  EXPECT_FALSE(t->view_table({{60, 1.0f}}).ok());
}

}  // namespace
