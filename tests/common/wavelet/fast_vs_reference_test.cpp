// The fast path must give the reference transform's coefficients, on random
// shapes, axis subsets, per-axis levels, wavelets, dtypes and thread counts.
#include <gtest/gtest.h>

#include <random>

#include "common/wavelet/dwt_fast.h"
#include "common/wavelet/dwt_reference.h"
#include "common/wavelet/transform_spec.h"
#include "tests/common/wavelet/test_util.h"

using namespace wtex;
using namespace wtex::wavelet;

namespace {

template <typename T>
void compare_on_random_shapes(int cases) {
  std::mt19937 rng(12345);
  const size_t sizes[] = {1, 2, 3, 4, 6, 8, 10, 12, 16, 18, 36, 64};
  const Wavelet wavelets[] = {Wavelet::Db1, Wavelet::Db2, Wavelet::Db4};
  for (int c = 0; c < cases; ++c) {
    const size_t rank = 1 + rng() % 6;
    Shape shape;
    std::vector<int> levels;
    size_t count = 1;
    for (size_t a = 0; a < rank; ++a) {
      size_t n = sizes[rng() % std::size(sizes)];
      while (count * n > 40000) n = sizes[rng() % 4];  // keep each case small
      count *= n;
      shape.push_back(n);
      const int max_l = std::min(4, max_periodic_levels(n));
      levels.push_back(n > 1 && rng() % 4 != 0 ? static_cast<int>(rng() % (max_l + 1)) : 0);
    }
    const Wavelet w = wavelets[rng() % 3];
    const auto x = test::random_tensor<T>(shape, static_cast<uint32_t>(c));
    Tensor<T> ref = x, fast = x;
    ASSERT_TRUE(forward_reference(ref.data(), shape, levels, w).ok());
    ASSERT_TRUE(forward_fast(fast.data(), shape, levels, w, 1 + c % 3).ok());
    const double tol = test::rel_tol<T>() * std::max(1.0, test::max_abs(ref));
    ASSERT_LE(test::max_abs_diff(fast, ref), tol)
        << "forward " << shape_to_string(shape) << " " << wavelet_name(w) << " case " << c;
    // Inverse of the same coefficients, both ways.
    Tensor<T> ref_back = ref, fast_back = ref;
    ASSERT_TRUE(inverse_reference(ref_back.data(), shape, levels, w).ok());
    ASSERT_TRUE(inverse_fast(fast_back.data(), shape, levels, w, 1 + c % 3).ok());
    ASSERT_LE(test::max_abs_diff(fast_back, ref_back), tol)
        << "inverse " << shape_to_string(shape) << " " << wavelet_name(w) << " case " << c;
    ASSERT_LE(test::max_abs_diff(fast_back, x), tol) << "round trip " << shape_to_string(shape);
  }
}

}  // namespace

TEST(FastVsReference, RandomShapesFloat) { compare_on_random_shapes<float>(300); }
TEST(FastVsReference, RandomShapesDouble) { compare_on_random_shapes<double>(300); }

TEST(FastVsReference, BatchFormEqualsGeneralForm) {
  const Shape block = {16, 16, 36};
  const std::vector<int> levels = {3, 2, 2};
  const size_t batch = 7;
  auto x = test::random_tensor<float>({batch, 16, 16, 36}, 99);
  Tensor<float> a = x, b = x, r = x;
  ASSERT_TRUE(forward_blocks(a.data(), batch, block, levels, Wavelet::Db2, 3).ok());
  const std::vector<int> full_levels = {0, 3, 2, 2};
  ASSERT_TRUE(forward_fast(b.data(), x.shape(), full_levels, Wavelet::Db2, 1).ok());
  ASSERT_TRUE(forward_reference(r.data(), x.shape(), full_levels, Wavelet::Db2).ok());
  EXPECT_EQ(a.storage(), b.storage());  // same code path per block: bit-identical
  EXPECT_LE(test::max_abs_diff(a, r), 1e-5 * test::max_abs(r));
  ASSERT_TRUE(inverse_blocks(a.data(), batch, block, levels, Wavelet::Db2, 2).ok());
  EXPECT_LE(test::max_abs_diff(a, x), 1e-5 * test::max_abs(x));
}

TEST(FastVsReference, ThreadCountDoesNotChangeBits) {
  auto x = test::random_tensor<double>({24, 8, 16, 16}, 5);
  const std::vector<int> levels = {0, 3, 2, 4};
  Tensor<double> one = x, many = x;
  ASSERT_TRUE(forward_fast(one.data(), x.shape(), levels, Wavelet::Db4, 1).ok());
  ASSERT_TRUE(forward_fast(many.data(), x.shape(), levels, Wavelet::Db4, 5).ok());
  EXPECT_EQ(one.storage(), many.storage());
  EXPECT_NE(one.storage(), x.storage());
}

TEST(FastVsReference, BigSingleBlockSplitsPassesOverThreads) {
  // No batch axis and >= 2^18 elements: each pass is split over the threads.
  for (Wavelet w : {Wavelet::Db2, Wavelet::Db4}) {
    auto x = test::random_tensor<float>({64, 64, 72}, 17);
    const std::vector<int> levels = {4, 2, 3};
    Tensor<float> one = x, many = x, ref = x;
    ASSERT_TRUE(forward_fast(one.data(), x.shape(), levels, w, 1).ok());
    ASSERT_TRUE(forward_fast(many.data(), x.shape(), levels, w, 3).ok());
    ASSERT_TRUE(forward_reference(ref.data(), x.shape(), levels, w).ok());
    EXPECT_EQ(one.storage(), many.storage());
    EXPECT_LE(test::max_abs_diff(many, ref), 1e-5 * test::max_abs(ref));
    ASSERT_TRUE(inverse_fast(many.data(), x.shape(), levels, w, 3).ok());
    ASSERT_TRUE(inverse_fast(one.data(), x.shape(), levels, w, 1).ok());
    EXPECT_EQ(one.storage(), many.storage());
    EXPECT_LE(test::max_abs_diff(many, x), 1e-5 * test::max_abs(x));
  }
}

TEST(FastVsReference, IndivisibleShapeIsRefused) {
  Tensor<float> x({12});
  const std::vector<int> levels = {3};
  auto st = forward_fast(x.data(), x.shape(), levels, Wavelet::Db2);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message().find("at most 2"), std::string::npos) << st.error().message();
  EXPECT_FALSE(forward_reference(x.data(), x.shape(), levels, Wavelet::Db2).ok());
}
