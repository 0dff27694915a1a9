#include "common/wavelet/sparse_selection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "common/wavelet/dwt_fast.h"
#include "tests/common/wavelet/test_util.h"

using namespace wtex;
using namespace wtex::wavelet;

namespace {

template <typename T>
std::vector<std::span<T>> split(Tensor<T>& t, size_t blocks) {
  std::vector<std::span<T>> out;
  const size_t per = t.size() / blocks;
  for (size_t b = 0; b < blocks; ++b) out.emplace_back(t.data() + b * per, per);
  return out;
}

template <typename T>
void check_parseval() {
  // 40 residual-like blocks of 8x8x16, db2, periodization, 3/3/3 levels.
  const size_t B = 40;
  const Shape block = {8, 8, 16};
  const std::vector<int> levels = {3, 3, 3};
  auto x = test::random_tensor<T>({B, 8, 8, 16}, 3);
  Tensor<T> c = x;
  ASSERT_TRUE(forward_blocks(c.data(), B, block, levels, Wavelet::Db2).ok());
  for (double frac : {0.01, 0.1, 0.5}) {
    Tensor<T> sparse = c;
    const uint64_t K = static_cast<uint64_t>(frac * static_cast<double>(c.size()));
    auto blocks = split(sparse, B);
    auto sel = keep_largest<T>(blocks, K);
    ASSERT_TRUE(sel.ok()) << sel.error().message();
    EXPECT_EQ(sel->stats.kept, K);  // random data: no ties
    Tensor<T> y = sparse;
    ASSERT_TRUE(inverse_blocks(y.data(), B, block, levels, Wavelet::Db2).ok());
    double err = 0;
    for (size_t i = 0; i < x.size(); ++i) {
      const double d = static_cast<double>(x[i]) - static_cast<double>(y[i]);
      err += d * d;
    }
    EXPECT_NEAR(sel->stats.dropped_energy, err, err * (sizeof(T) == 4 ? 1e-4 : 1e-10))
        << "fraction " << frac;
    EXPECT_GT(err, 0.0);
  }
}

}  // namespace

TEST(SparseSelection, DroppedEnergyEqualsSquaredErrorFloat) { check_parseval<float>(); }
TEST(SparseSelection, DroppedEnergyEqualsSquaredErrorDouble) { check_parseval<double>(); }

TEST(SparseSelection, KeepsExactlyTheLargest) {
  auto t = test::random_tensor<double>({16, 500}, 11);
  std::vector<double> mags;
  for (size_t i = 0; i < t.size(); ++i) mags.push_back(std::fabs(t[i]));
  std::sort(mags.begin(), mags.end(), std::greater<double>());
  for (uint64_t K : {1u, 7u, 100u, 4321u, 7999u}) {
    Tensor<double> s = t;
    auto blocks = split(s, 16);
    auto sel = keep_largest<double>(blocks, K);
    ASSERT_TRUE(sel.ok());
    EXPECT_EQ(sel->threshold, mags[K - 1]);
    EXPECT_EQ(sel->stats.kept, K);
    double kept_energy = 0;
    for (uint64_t i = 0; i < K; ++i) kept_energy += mags[i] * mags[i];
    EXPECT_NEAR(sel->stats.kept_energy, kept_energy, 1e-9 * kept_energy);
    size_t nonzero = 0;
    for (size_t i = 0; i < s.size(); ++i) {
      if (s[i] != 0) {
        ++nonzero;
        EXPECT_GE(std::fabs(s[i]), mags[K - 1]);
      }
    }
    EXPECT_EQ(nonzero, K);
  }
}

TEST(SparseSelection, ShardedHistogramsGiveTheSameThresholdAsOne) {
  auto t = test::random_tensor<float>({30, 333}, 21);
  MagnitudeHistogram whole, merged;
  ASSERT_TRUE(whole.add(std::span<const float>(t.data(), t.size())).ok());
  for (size_t b = 0; b < 30; ++b) {
    MagnitudeHistogram part;
    ASSERT_TRUE(part.add(std::span<const float>(t.data() + b * 333, 333)).ok());
    merged.merge(part);
  }
  EXPECT_EQ(merged.total_count(), whole.total_count());
  const auto b1 = boundary_for_keep_count(whole, 1234), b2 = boundary_for_keep_count(merged, 1234);
  EXPECT_EQ(b1.bin, b2.bin);
  EXPECT_EQ(b1.need, b2.need);
  std::vector<double> v1, v2;
  collect_bin(std::span<const float>(t.data(), t.size()), b1.bin, v1);
  for (size_t b = 0; b < 30; ++b) collect_bin(std::span<const float>(t.data() + b * 333, 333), b2.bin, v2);
  EXPECT_EQ(threshold_for_keep_count(b1, v1), threshold_for_keep_count(b2, v2));
}

TEST(SparseSelection, ErrorBudgetIsMetAndTight) {
  auto t = test::random_tensor<double>({8, 1000}, 4);
  std::vector<double> sq;
  for (size_t i = 0; i < t.size(); ++i) sq.push_back(t[i] * t[i]);
  std::sort(sq.begin(), sq.end());
  for (double budget : {0.0, 1.0, 50.0, 1000.0}) {
    Tensor<double> s = t;
    auto blocks = split(s, 8);
    auto sel = keep_within_error<double>(blocks, budget);
    ASSERT_TRUE(sel.ok());
    EXPECT_LE(sel->stats.dropped_energy, budget + 1e-12);
    // Dropping one more (the smallest kept) would exceed the budget.
    const double next = sq[sel->stats.dropped];
    EXPECT_GT(sel->stats.dropped_energy + next, budget);
  }
}

TEST(SparseSelection, PsnrTargetIsReached) {
  auto t = test::random_tensor<double>({4, 4096}, 8);
  const double peak = test::max_abs(t);
  const double target_db = 30.0;
  const double budget = squared_error_for_psnr(target_db, peak, t.size());
  Tensor<double> s = t;
  auto blocks = split(s, 4);
  auto sel = keep_within_error<double>(blocks, budget);
  ASSERT_TRUE(sel.ok());
  EXPECT_GE(psnr_db(sel->stats.dropped_energy, peak, t.size()), target_db);
  EXPECT_LT(sel->stats.kept, t.size());
  EXPECT_GT(sel->stats.kept, 0u);
}

TEST(SparseSelection, EdgeCases) {
  Tensor<float> t({6}, {0, 0, 1, -2, 3, 0});
  {
    Tensor<float> s = t;
    std::vector<std::span<float>> b = {std::span<float>(s.data(), s.size())};
    auto sel = keep_largest<float>(b, 0);
    ASSERT_TRUE(sel.ok());
    EXPECT_EQ(sel->stats.kept, 0u);
    EXPECT_DOUBLE_EQ(sel->stats.dropped_energy, 14.0);
  }
  {
    Tensor<float> s = t;
    std::vector<std::span<float>> b = {std::span<float>(s.data(), s.size())};
    auto sel = keep_largest<float>(b, 100);  // more than exist: every nonzero, zeros never "kept"
    ASSERT_TRUE(sel.ok());
    EXPECT_EQ(sel->stats.kept, 3u);
    EXPECT_DOUBLE_EQ(sel->stats.dropped_energy, 0.0);
  }
  {
    Tensor<float> s({2}, {1.0f, std::nanf("")});
    std::vector<std::span<float>> b = {std::span<float>(s.data(), s.size())};
    auto sel = keep_largest<float>(b, 1);
    ASSERT_FALSE(sel.ok());
    EXPECT_EQ(sel.error().code(), ErrorCode::InvalidData);
  }
}

TEST(SparseSelection, BinsAreInMagnitudeOrder) {
  double prev = 0;
  int prev_bin = MagnitudeHistogram::bin_of(0);
  for (double m = 1e-30; m < 1e30; m *= 1.37) {
    const int b = MagnitudeHistogram::bin_of(m);
    EXPECT_GE(b, prev_bin) << prev << " -> " << m;
    EXPECT_LT(b, MagnitudeHistogram::kBins);
    prev_bin = b;
    prev = m;
  }
  EXPECT_EQ(MagnitudeHistogram::bin_of(-3.0), MagnitudeHistogram::bin_of(3.0));
}
