// Stability suite, quantization and storage (docs/stability.md): the
// encoder's coefficient pass (apply_pass) on blocks whose magnitudes differ
// by 60 orders, in the paper's 4-byte integer mode and in compact mode; the
// budgets "nothing" and "everything" through selection, the container and
// the decoder's --budget prefix.
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "common/container/coefficients_section.h"
#include "common/decode/block_decoder.h"
#include "common/wavelet/sparse_selection.h"
#include "encoder/core/coefficient_passes.h"
#include "tests/support/block_scene.h"

namespace wtex::encoder {
namespace {

double peak(const std::vector<float>& v) {
  double m = 0;
  for (float x : v) m = std::max(m, std::fabs(double(x)));
  return m;
}

// 1e30 down to 2e-38 (the smallest normal floats) and an all-zero block.
const std::vector<float> kScales = {1e30f, 1e20f, 1e10f, 1.0f, 1e-10f, 1e-20f, 1e-30f, 1e-36f, 2e-38f, 0.0f};

void check_quantized(Quantization q, double step, double rel_tol) {
  BlockScene scene(kScales);
  auto applied = apply_pass(scene.ctx, 0.0, q, step);  // threshold 0: keep every nonzero coefficient
  ASSERT_TRUE(applied.ok()) << applied.error().message();
  double worst = 0;
  for (size_t f = 0; f < kScales.size(); ++f) {
    std::vector<float> values[3];
    scene.block_values(f, values);
    for (int c = 0; c < 3; ++c) {
      const container::CoefficientBlock& b = applied->blocks[f * 3 + c];
      SCOPED_TRACE("face scale " + std::to_string(kScales[f]) + " channel " + std::to_string(c));
      // The stored scale is a positive normal float (the reader rejects
      // anything else) and every integer has headroom below INT32_MAX.
      ASSERT_TRUE(std::isfinite(b.scale));
      ASSERT_GE(b.scale, std::numeric_limits<float>::min());
      for (int32_t v : b.quantized) ASSERT_LE(std::abs(int64_t(v)), int64_t(1) << 30);
      const Tensor<float> back = scene.decode(b);
      const double p = peak(values[c]);
      double err = 0;
      for (size_t i = 0; i < values[c].size(); ++i) {
        ASSERT_TRUE(std::isfinite(back[i]));
        err = std::max(err, std::fabs(double(back[i]) - values[c][i]));
      }
      // Relative to the block's own peak: each block keeps its precision
      // however large its neighbours are. Below ~1.2e-29 (2^30 · FLT_MIN)
      // the step is floored at FLT_MIN, so the error is at most FLT_MIN.
      const double allowed = std::max(rel_tol * p, double(std::numeric_limits<float>::min()));
      EXPECT_LE(err, allowed) << "peak " << p;
      if (p > 2e-29) worst = std::max(worst, err / p);  // above the FLT_MIN floor
    }
  }
  // What the container reader will accept: serialize and parse it back.
  container::CoefficientSet set;
  set.encoding = q == Quantization::Compact ? container::EntryEncoding::ContextCoded : container::EntryEncoding::QuantizedInt32;
  set.axes = scene.transform.axes;
  set.blocks = applied->blocks;
  auto bytes = container::serialize_coefficients(set);
  ASSERT_TRUE(bytes.ok()) << bytes.error().message();
  auto view = container::parse_coefficients(bytes.value(), "stability");
  ASSERT_TRUE(view.ok()) << view.error().message();
  EXPECT_EQ(view->block_count(), kScales.size() * 3);
  std::printf("worst per-block error / block peak (peaks above 2e-29): %.2e\n", worst);
}

TEST(QuantizationStability, PaperInt32ModeHasNoOverflowAcross68OrdersOfMagnitude) {
  // 2^-30 of the peak from rounding, plus the fp32 transform (~1e-6).
  check_quantized(Quantization::Int32, 0.0, 4e-6);
}

TEST(QuantizationStability, CompactModeHasNoOverflowAcross68OrdersOfMagnitude) {
  // A step of 1e-38 (below every block's own resolution floor): the
  // integers are still capped at 2^30 per block.
  check_quantized(Quantization::Compact, 1e-38, 4e-6);
}

TEST(QuantizationStability, BudgetOfNothingAndOfEverything) {
  BlockScene scene({1.0f, 1e-3f, 1e3f});
  // Nothing: an infinite threshold keeps no coefficient; the decode is 0.
  auto none = apply_pass(scene.ctx, std::numeric_limits<double>::infinity(), Quantization::Int32);
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(none->stats.kept, 0u);
  for (const auto& b : none->blocks) {
    EXPECT_TRUE(b.indices.empty());
    EXPECT_EQ(b.scale, 1.0f);  // an empty block keeps scale 1, a valid positive number
    const Tensor<float> t = scene.decode(b);
    for (size_t i = 0; i < t.size(); ++i) ASSERT_EQ(t[i], 0.0f);
  }
  EXPECT_NEAR(none->valid_squared_error, none->valid_energy, 1e-6 * none->valid_energy);
  // Everything: threshold 0 keeps every nonzero coefficient.
  auto all = apply_pass(scene.ctx, 0.0, Quantization::Float32);
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->stats.kept + all->stats.dropped, 3 * 3 * scene.transform.padded_elements());
  EXPECT_LE(all->valid_squared_error, 1e-10 * all->valid_energy);
  // The container takes both, and the decoder's --budget prefix of 0 and 1.
  for (const ApplyResult* r : {&none.value(), &all.value()}) {
    container::CoefficientSet set;
    set.encoding = r == &none.value() ? container::EntryEncoding::QuantizedInt32 : container::EntryEncoding::Float32;
    set.axes = scene.transform.axes;
    set.blocks = r->blocks;
    auto bytes = container::serialize_coefficients(set);
    ASSERT_TRUE(bytes.ok()) << bytes.error().message();
    auto view = container::parse_coefficients(bytes.value(), "stability");
    ASSERT_TRUE(view.ok()) << view.error().message();
    for (size_t b = 0; b < view->block_count(); ++b) {
      const uint32_t n = view->block(b).entry_count;
      EXPECT_EQ(decode::budget_entry_count(n, 0.0), 0u);
      EXPECT_EQ(decode::budget_entry_count(n, -1.0), 0u);
      EXPECT_EQ(decode::budget_entry_count(n, std::numeric_limits<double>::quiet_NaN()), 0u);
      EXPECT_EQ(decode::budget_entry_count(n, 1.0), n);
      EXPECT_EQ(decode::budget_entry_count(n, 1e9), n);
      EXPECT_EQ(decode::budget_entry_count(n, 1e-300), n > 0 ? 1u : 0u);  // any positive budget keeps one
    }
  }
}

TEST(QuantizationStability, GlobalSelectionOfNothingAndEverythingAcrossMagnitudes) {
  // Blocks of 1e-30 and 1e30 magnitude: keep 0, keep all, keep more than
  // there are, and the error-budget forms at 0 and at +inf.
  std::vector<float> a(64), b(64);
  for (size_t i = 0; i < 64; ++i) {
    a[i] = float(1e-30 * (1 + i));
    b[i] = float(1e30 * (1 + i));
  }
  a[3] = 0.0f;  // a zero is never "kept"
  const uint64_t nonzero = 127;
  for (uint64_t keep : {uint64_t(0), uint64_t(1), uint64_t(64), nonzero, uint64_t(1000)}) {
    std::vector<float> ca = a, cb = b;
    std::vector<std::span<float>> blocks = {std::span<float>(ca), std::span<float>(cb)};
    auto sel = wavelet::keep_largest<float>(blocks, keep);
    ASSERT_TRUE(sel.ok()) << sel.error().message();
    EXPECT_EQ(sel->stats.kept, std::min(keep, nonzero)) << keep;
    EXPECT_TRUE(std::isfinite(sel->stats.kept_energy));
    EXPECT_TRUE(std::isfinite(sel->stats.dropped_energy));
    if (keep == 64) {  // exactly the 1e30 block survives
      for (float x : cb) EXPECT_NE(x, 0.0f);
      for (float x : ca) EXPECT_EQ(x, 0.0f);
    }
  }
  for (double budget : {0.0, std::numeric_limits<double>::infinity()}) {
    std::vector<float> ca = a, cb = b;
    std::vector<std::span<float>> blocks = {std::span<float>(ca), std::span<float>(cb)};
    auto sel = wavelet::keep_within_error<float>(blocks, budget);
    ASSERT_TRUE(sel.ok()) << sel.error().message();
    EXPECT_EQ(sel->stats.kept, budget == 0 ? nonzero : 0u) << budget;
  }
}

}  // namespace
}  // namespace wtex::encoder
