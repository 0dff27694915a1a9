#include "common/wavelet/padding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/wavelet/dwt.h"
#include "tests/common/wavelet/test_util.h"

using namespace wtex;
using namespace wtex::wavelet;

namespace {

TransformSpec spec_1d(size_t n, int levels, Padding p) { return TransformSpec{{n}, {levels}, {false}, p}; }

// Energy outside the approximation band of a 1-D coefficient vector.
double detail_energy(const Tensor<double>& c, int levels) {
  const size_t approx = c.size() >> levels;
  double e = 0;
  for (size_t i = approx; i < c.size(); ++i) e += c[i] * c[i];
  return e;
}

}  // namespace

TEST(Padding, ZeroPadAppendsZerosAndCropUndoesIt) {
  Tensor<double> x({5}, {1, 2, 3, 4, 5});
  const auto spec = spec_1d(5, 3, Padding::Zero);
  auto p = pad_to_spec(x, spec);
  ASSERT_EQ(p.shape(), (Shape{8}));
  EXPECT_EQ(p.storage(), (std::vector<double>{1, 2, 3, 4, 5, 0, 0, 0}));
  EXPECT_EQ(crop_to_spec(p, spec).storage(), x.storage());
}

TEST(Padding, SmoothPadMirrorsAndReturnsToTheStart) {
  Tensor<double> x({5}, {1, 2, 3, 4, 5});
  auto p = pad_to_spec(x, spec_1d(5, 3, Padding::Smooth));
  ASSERT_EQ(p.shape(), (Shape{8}));
  // Pad k = 0..2 blends x[4-k] (mirror of the end) into x[2-k] (mirror of the
  // start) with weight (k+1)/4.
  EXPECT_DOUBLE_EQ(p[5], 0.75 * 5 + 0.25 * 3);
  EXPECT_DOUBLE_EQ(p[6], 0.5 * 4 + 0.5 * 2);
  EXPECT_DOUBLE_EQ(p[7], 0.25 * 3 + 0.75 * 1);
}

TEST(Padding, SmoothPutsLessEnergyInDetailsThanZero) {
  // A smooth, non-periodic ramp with an offset: zero padding makes a jump at
  // the end and at the wrap; smooth padding does not.
  for (size_t n : {13, 27, 50}) {
    Tensor<double> x({n});
    for (size_t i = 0; i < n; ++i) x[i] = 2.0 + std::sin(0.1 * static_cast<double>(i));
    double e[2];
    int k = 0;
    for (Padding pad : {Padding::Zero, Padding::Smooth}) {
      const auto spec = spec_1d(n, 3, pad);
      auto c = forward(x, spec, Wavelet::Db2);
      ASSERT_TRUE(c.ok());
      e[k++] = detail_energy(*c, 3);
    }
    std::printf("n=%zu detail energy: zero %.4g smooth %.4g\n", n, e[0], e[1]);
    EXPECT_LT(e[1], 0.2 * e[0]) << "n=" << n << " zero " << e[0] << " smooth " << e[1];
  }
}

TEST(Padding, PadLongerThanSignalStaysInRange) {
  Tensor<float> x({2, 3}, {1, 2, 3, 4, 5, 6});
  TransformSpec spec{{2, 3}, {0, 4}, {true, false}, Padding::Smooth};
  auto p = pad_to_spec(x, spec);
  ASSERT_EQ(p.shape(), (Shape{2, 16}));
  for (size_t i = 0; i < 16; ++i) {
    EXPECT_GE(p[i], 1.0f);
    EXPECT_LE(p[i], 3.0f);
    EXPECT_GE(p[16 + i], 4.0f);
    EXPECT_LE(p[16 + i], 6.0f);
  }
  EXPECT_EQ(crop_to_spec(p, spec).storage(), x.storage());
}
