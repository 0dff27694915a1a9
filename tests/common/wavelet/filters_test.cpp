#include "common/wavelet/filters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "tests/common/wavelet/test_util.h"

using namespace wtex::wavelet;

namespace {
const Wavelet kAll[] = {Wavelet::Db1, Wavelet::Db2, Wavelet::Db4};
}

TEST(Filters, ParseNames) {
  EXPECT_EQ(parse_wavelet("db1").value(), Wavelet::Db1);
  EXPECT_EQ(parse_wavelet("haar").value(), Wavelet::Db1);
  EXPECT_EQ(parse_wavelet("db2").value(), Wavelet::Db2);
  EXPECT_EQ(parse_wavelet("db4").value(), Wavelet::Db4);
  auto bad = parse_wavelet("db3");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code(), wtex::ErrorCode::InvalidArgument);
  EXPECT_NE(bad.error().message().find("db3"), std::string::npos);
}

TEST(Filters, Db2MatchesPaperEquations27To34) {
  const FilterBank& b = filter_bank(Wavelet::Db2);
  ASSERT_EQ(b.length, 4);
  const double p[] = {0.4829629131445341, 0.8365163037378077, 0.2241438680420134, -0.1294095225512603};
  for (int k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(b.rec_lo[k], p[k]);
  // Paper eqs. 31-34: q_{-2..1} = p3, -p2, p1, -p0: our rec_hi in that order.
  const double q[] = {-0.1294095225512603, -0.2241438680420134, 0.8365163037378077, -0.4829629131445341};
  for (int k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(b.rec_hi[k], q[k]);
}

// sum_k a[k] b[k + shift] over the taps that exist.
double correlation(const std::array<double, kMaxFilterTaps>& a, const std::array<double, kMaxFilterTaps>& b, int F,
                   int shift) {
  double s = 0;
  for (int k = 0; k < F; ++k) {
    if (k + shift >= 0 && k + shift < F) s += a[k] * b[k + shift];
  }
  return s;
}

TEST(Filters, Orthonormal) {
  for (Wavelet w : kAll) {
    const FilterBank& b = filter_bank(w);
    const int F = b.length;
    double sum = 0, hsum = 0;
    for (int k = 0; k < F; ++k) {
      sum += b.rec_lo[k];
      hsum += b.rec_hi[k];
    }
    EXPECT_NEAR(sum, std::sqrt(2.0), 1e-14) << wavelet_name(w);
    EXPECT_NEAR(hsum, 0.0, 1e-14) << wavelet_name(w);
    for (int shift = -(F - 2); shift <= F - 2; shift += 2) {
      const double expect = shift == 0 ? 1.0 : 0.0;  // unit norm, orthogonal to its even shifts
      EXPECT_NEAR(correlation(b.rec_lo, b.rec_lo, F, shift), expect, 1e-14) << wavelet_name(w) << " " << shift;
      EXPECT_NEAR(correlation(b.rec_hi, b.rec_hi, F, shift), expect, 1e-14) << wavelet_name(w) << " " << shift;
      EXPECT_NEAR(correlation(b.rec_lo, b.rec_hi, F, shift), 0.0, 1e-14) << wavelet_name(w) << " " << shift;
    }
  }
}

TEST(Filters, DecompositionFiltersAreTimeReverses) {
  for (Wavelet w : kAll) {
    const FilterBank& b = filter_bank(w);
    for (int k = 0; k < b.length; ++k) {
      EXPECT_EQ(b.dec_lo[k], b.rec_lo[b.length - 1 - k]);
      EXPECT_EQ(b.dec_hi[k], b.rec_hi[b.length - 1 - k]);
    }
  }
}

TEST(Filters, AgreeWithPyWavelets) {
  for (Wavelet w : kAll) {
    const std::string cmd = wtex::test::python() + " -c \"import pywt; w = pywt.Wavelet('" + wavelet_name(w) +
                            "'); print(' '.join(repr(v) for v in w.dec_lo + w.dec_hi + w.rec_lo + w.rec_hi))\"";
    auto r = wtex::test::run_command(cmd);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::istringstream in(r.output);
    std::vector<double> v;
    double x;
    while (in >> x) v.push_back(x);
    const FilterBank& b = filter_bank(w);
    ASSERT_EQ(v.size(), size_t(4 * b.length)) << r.output;
    for (int k = 0; k < b.length; ++k) {
      EXPECT_NEAR(b.dec_lo[k], v[k], 1e-15) << wavelet_name(w);
      EXPECT_NEAR(b.dec_hi[k], v[b.length + k], 1e-15) << wavelet_name(w);
      EXPECT_NEAR(b.rec_lo[k], v[2 * b.length + k], 1e-15) << wavelet_name(w);
      EXPECT_NEAR(b.rec_hi[k], v[3 * b.length + k], 1e-15) << wavelet_name(w);
    }
  }
}
