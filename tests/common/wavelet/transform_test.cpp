// Perfect reconstruction, energy preservation and known answers of the
// whole-tensor API (padding + transform + crop), reference and fast.
#include <gtest/gtest.h>

#include <cmath>

#include "common/wavelet/dwt.h"
#include "common/wavelet/padding.h"
#include "tests/common/wavelet/test_util.h"

using namespace wtex;
using namespace wtex::wavelet;

namespace {

const Wavelet kAll[] = {Wavelet::Db1, Wavelet::Db2, Wavelet::Db4};
const Implementation kImpls[] = {Implementation::Reference, Implementation::Fast};

struct Case {
  Shape shape;
  std::vector<int> levels;
  std::vector<bool> periodic;
};

std::vector<Case> sweep_cases() {
  std::vector<Case> cases;
  // Rank 1, every even size 2..64 at the levels it allows (capped at 4), plus
  // padded (non-periodic) odd sizes.
  for (size_t n = 2; n <= 64; n += 2) {
    cases.push_back({{n}, {std::min(4, max_periodic_levels(n))}, {true}});
  }
  for (size_t n : {3, 5, 7, 13, 31, 33}) cases.push_back({{n}, {3}, {false}});
  // Turntable-style periodic axes with odd factors: 36 -> 18 -> 9.
  cases.push_back({{3, 16, 16, 36}, {0, 3, 3, 2}, {true, true, true, true}});
  cases.push_back({{6, 36}, {1, 2}, {true, true}});
  cases.push_back({{64, 8}, {6, 3}, {true, true}});
  cases.push_back({{8, 12, 10}, {3, 2, 1}, {true, true, true}});
  cases.push_back({{16, 36, 8}, {3, 2, 1}, {true, true, true}});
  // Mixed: periodic view axis, padded texel axes.
  cases.push_back({{2, 13, 11, 36}, {0, 2, 3, 2}, {true, false, false, true}});
  cases.push_back({{2, 4, 6, 8, 4}, {1, 2, 1, 3, 2}, {true, true, true, true, true}});
  cases.push_back({{2, 4, 2, 4, 4, 2}, {1, 2, 1, 2, 2, 1}, {true, true, true, true, true, true}});
  cases.push_back({{3, 5, 2, 7, 4, 6}, {0, 2, 1, 3, 2, 1}, {true, false, true, false, true, true}});
  return cases;
}

template <typename T>
void check_perfect_reconstruction() {
  uint32_t seed = 1;
  for (const Case& c : sweep_cases()) {
    for (Padding pad : {Padding::Zero, Padding::Smooth}) {
      TransformSpec spec{c.shape, c.levels, c.periodic, pad};
      ASSERT_TRUE(validate_spec(spec).ok()) << shape_to_string(c.shape);
      const bool any_padded = padded_shape(spec) != spec.shape;
      if (pad == Padding::Smooth && !any_padded) continue;  // same as Zero
      const auto x = test::random_tensor<T>(c.shape, seed++);
      for (Wavelet w : kAll) {
        for (Implementation impl : kImpls) {
          auto coeffs = forward(x, spec, w, impl);
          ASSERT_TRUE(coeffs.ok()) << coeffs.error().message();
          EXPECT_EQ(coeffs->shape(), padded_shape(spec));
          // Orthonormal: the padded input's energy is preserved exactly.
          const double e_in = test::energy(pad_to_spec(x, spec));
          EXPECT_NEAR(test::energy(*coeffs), e_in, e_in * test::rel_tol<T>());
          auto back = inverse(*coeffs, spec, w, impl);
          ASSERT_TRUE(back.ok()) << back.error().message();
          EXPECT_LE(test::max_abs_diff(*back, x), test::rel_tol<T>() * test::max_abs(x))
              << shape_to_string(c.shape) << " " << wavelet_name(w) << " " << padding_name(pad)
              << (impl == Implementation::Fast ? " fast" : " reference");
        }
      }
    }
  }
}

}  // namespace

TEST(Transform, PerfectReconstructionFloat) { check_perfect_reconstruction<float>(); }
TEST(Transform, PerfectReconstructionDouble) { check_perfect_reconstruction<double>(); }

TEST(Transform, HaarKnownAnswer) {
  // pywt.dwt([1, 2, 3, 4], 'db1', mode='periodization') = ([3, 7]/sqrt2, [-1, -1]/sqrt2)
  Tensor<double> x({4}, {1, 2, 3, 4});
  auto spec = make_spec({4}, std::vector<int>{0}, 1, false);
  ASSERT_TRUE(spec.ok());
  for (Implementation impl : kImpls) {
    auto c = forward(x, *spec, Wavelet::Db1, impl);
    ASSERT_TRUE(c.ok());
    const double r = std::sqrt(0.5);
    EXPECT_NEAR((*c)[0], 3 * r, 1e-15);
    EXPECT_NEAR((*c)[1], 7 * r, 1e-15);
    EXPECT_NEAR((*c)[2], -r, 1e-15);
    EXPECT_NEAR((*c)[3], -r, 1e-15);
  }
}

TEST(Transform, ConstantGoesToApproximationOnly) {
  // A constant c over an n-D box: each level and axis multiplies the
  // approximation by sqrt(2) and leaves zero details.
  const Shape shape = {8, 16, 12};
  Tensor<double> x(shape);
  for (size_t i = 0; i < x.size(); ++i) x[i] = 0.75;
  auto spec = make_spec(shape, std::vector<int>{0, 1, 2}, 2, false);
  ASSERT_TRUE(spec.ok());
  for (Wavelet w : kAll) {
    for (Implementation impl : kImpls) {
      auto c = forward(x, *spec, w, impl);
      ASSERT_TRUE(c.ok());
      const auto strides = c_strides(shape);
      const double expect = 0.75 * std::pow(2.0, 2 * 3 / 2.0);
      for (size_t i = 0; i < shape[0]; ++i)
        for (size_t j = 0; j < shape[1]; ++j)
          for (size_t k = 0; k < shape[2]; ++k) {
            const bool approx = i < 2 && j < 4 && k < 3;
            EXPECT_NEAR((*c)[i * strides[0] + j * strides[1] + k], approx ? expect : 0.0, 1e-12);
          }
    }
  }
}

TEST(Transform, PeriodicAxisRefusesTooManyLevels) {
  auto spec = make_spec({3, 16, 16, 36}, std::vector<int>{1, 2, 3}, 3, false);
  ASSERT_FALSE(spec.ok());
  EXPECT_EQ(spec.error().code(), ErrorCode::InvalidArgument);
  EXPECT_NE(spec.error().message().find("axis 3 (length 36)"), std::string::npos) << spec.error().message();
  EXPECT_NE(spec.error().message().find("at most 2"), std::string::npos) << spec.error().message();
}

TEST(Transform, NonPeriodicAxisIsPaddedAndPeriodicAxisIsNot) {
  auto spec = make_spec({3, 13, 11, 36}, std::vector<int>{1, 2, 3}, 2, true, std::vector<int>{3});
  ASSERT_TRUE(spec.ok()) << spec.error().message();
  EXPECT_EQ(padded_shape(*spec), (Shape{3, 16, 12, 36}));
  EXPECT_EQ(spec->levels, (std::vector<int>{0, 2, 2, 2}));
}

TEST(Transform, LengthOneAxesAreNotTransformed) {
  auto spec = make_spec({1, 8, 1}, std::vector<int>{0, 1, 2}, 3, false);
  ASSERT_TRUE(spec.ok());
  EXPECT_EQ(spec->levels, (std::vector<int>{0, 3, 0}));
}

TEST(Transform, ShapeMismatchIsAnError) {
  auto spec = make_spec({8, 8}, std::vector<int>{0, 1}, 1, false);
  ASSERT_TRUE(spec.ok());
  Tensor<float> wrong({8, 4});
  auto c = forward(wrong, *spec, Wavelet::Db2);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().code(), ErrorCode::InvalidArgument);
}
