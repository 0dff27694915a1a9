// The separable decomposition (2-D Mallat over axes 0-1 ⊗ a 1-D transform
// along each other axis) against an explicit per-axis construction, reference vs fast,
// orthonormality, and that it really differs from the non-standard Mallat
// form when the levels are mixed.
#include <gtest/gtest.h>

#include <cmath>

#include "common/wavelet/dwt.h"
#include "common/wavelet/dwt_reference.h"
#include "tests/common/wavelet/test_util.h"

using namespace wtex;
using namespace wtex::wavelet;

namespace {

TransformSpec block_spec(Decomposition d, Padding p = Padding::Zero) {
  // x, y: 8x8 periodic, 3 levels; a periodic 12-sample axis (2 levels) and a
  // padded 5-sample axis (1 level): the shape of a residual block.
  TransformSpec s{{8, 8, 12, 5}, {3, 3, 2, 1}, {true, true, true, false}, p};
  s.decomposition = d;
  return s;
}

TEST(Decomposition, ParsesNames) {
  EXPECT_EQ(parse_decomposition("mallat").value(), Decomposition::Mallat);
  EXPECT_EQ(parse_decomposition("separable").value(), Decomposition::Separable);
  EXPECT_FALSE(parse_decomposition("standard").ok());
  EXPECT_STREQ(decomposition_name(Decomposition::Separable), "separable");
}

TEST(Decomposition, PassesSplitPatchAxesFromEachSamplingAxis) {
  const std::vector<int> levels{3, 3, 2, 1, 0};
  auto m = decomposition_passes(levels, Decomposition::Mallat);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], levels);
  auto s = decomposition_passes(levels, Decomposition::Separable);
  ASSERT_EQ(s.size(), 3u);  // an axis without levels has no pass
  EXPECT_EQ(s[0], (std::vector<int>{3, 3, 0, 0, 0}));
  EXPECT_EQ(s[1], (std::vector<int>{0, 0, 2, 0, 0}));
  EXPECT_EQ(s[2], (std::vector<int>{0, 0, 0, 1, 0}));
  // Rank 2 (no sampling axes): a single pass.
  EXPECT_EQ(decomposition_passes(std::vector<int>{2, 2}, Decomposition::Separable).size(), 1u);
}

TEST(Decomposition, SeparableEqualsExplicitPerAxisPasses) {
  const TransformSpec spec = block_spec(Decomposition::Separable);
  auto x = test::random_tensor<double>(spec.shape, 11);
  auto c = forward(x, spec, Wavelet::Db2, Implementation::Fast, 1);
  ASSERT_TRUE(c.ok()) << c.error().message();
  // By hand: pad and transform axis 3, then axis 2 alone, then the patch.
  TransformSpec plain = block_spec(Decomposition::Mallat);
  plain.levels = {0, 0, 0, 1};
  auto by_hand = forward(x, plain, Wavelet::Db2, Implementation::Reference, 1).value();  // pads axis 3 to 6
  for (const std::vector<int>& levels : {std::vector<int>{0, 0, 2, 0}, std::vector<int>{3, 3, 0, 0}})
    ASSERT_TRUE(forward_reference(by_hand.data(), by_hand.shape(), levels, Wavelet::Db2).ok());
  EXPECT_LT(test::max_abs_diff(c.value(), by_hand), 1e-12);
  // Not the non-standard transform over the two sampling axes together.
  TransformSpec sampling_mallat = block_spec(Decomposition::Mallat);
  sampling_mallat.levels = {0, 0, 2, 1};
  auto joint = forward(x, sampling_mallat, Wavelet::Db2, Implementation::Reference, 1).value();
  ASSERT_TRUE(forward_reference(joint.data(), joint.shape(), std::vector<int>{3, 3, 0, 0}, Wavelet::Db2).ok());
  EXPECT_GT(test::max_abs_diff(c.value(), joint), 1e-3);
}

TEST(Decomposition, SeparableReferenceAndFastAgreeAndRoundTrip) {
  for (Wavelet w : {Wavelet::Db1, Wavelet::Db2, Wavelet::Db4})
    for (Padding p : {Padding::Zero, Padding::Smooth}) {
      const TransformSpec spec = block_spec(Decomposition::Separable, p);
      auto x = test::random_tensor<double>(spec.shape, 3);
      auto fast = forward(x, spec, w, Implementation::Fast, 1).value();
      auto ref = forward(x, spec, w, Implementation::Reference, 1).value();
      EXPECT_LT(test::max_abs_diff(fast, ref), 1e-12) << wavelet_name(w);
      auto back = inverse(fast, spec, w, Implementation::Fast, 1).value();
      EXPECT_LT(test::max_abs_diff(back, x), 1e-11) << wavelet_name(w);
      auto back_ref = inverse(ref, spec, w, Implementation::Reference, 1).value();
      EXPECT_LT(test::max_abs_diff(back_ref, x), 1e-11) << wavelet_name(w);
    }
}

TEST(Decomposition, SeparableIsOrthonormal) {
  // Periodic everywhere (no padding), so Parseval holds exactly.
  TransformSpec spec{{8, 8, 12}, {3, 3, 2}, {true, true, true}, Padding::Zero};
  spec.decomposition = Decomposition::Separable;
  auto x = test::random_tensor<double>(spec.shape, 5);
  auto c = forward(x, spec, Wavelet::Db2, Implementation::Fast, 1).value();
  double ex = 0, ec = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    ex += x[i] * x[i];
    ec += c[i] * c[i];
  }
  EXPECT_NEAR(ec, ex, 1e-9 * ex);
}

TEST(Decomposition, DiffersFromMallatWithMixedLevels) {
  auto x = test::random_tensor<double>({8, 8, 12}, 9);
  TransformSpec s{{8, 8, 12}, {3, 3, 2}, {true, true, true}, Padding::Zero};
  auto mallat = forward(x, s, Wavelet::Db2, Implementation::Fast, 1).value();
  s.decomposition = Decomposition::Separable;
  auto separable = forward(x, s, Wavelet::Db2, Implementation::Fast, 1).value();
  EXPECT_GT(test::max_abs_diff(mallat, separable), 1e-3);
  // With one transformed group only, both are the same transform.
  TransformSpec flat{{8, 8, 12}, {3, 3, 0}, {true, true, true}, Padding::Zero};
  auto a = forward(x, flat, Wavelet::Db2, Implementation::Fast, 1).value();
  flat.decomposition = Decomposition::Separable;
  auto b = forward(x, flat, Wavelet::Db2, Implementation::Fast, 1).value();
  EXPECT_LT(test::max_abs_diff(a, b), 1e-15);
}

}  // namespace
