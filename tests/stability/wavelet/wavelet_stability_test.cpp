// Stability suite, wavelets (docs/stability.md): the n-D periodized
// Daubechies transform (common/wavelet) on extreme magnitudes, constant and
// impulse tensors, tiny, odd and non-power-of-two axes, rank 8, and float32
// against float64. Every case checks finiteness, perfect reconstruction,
// Parseval where the transform is orthonormal (no padding) and that the fast
// path agrees with the reference path.
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/wavelet/dwt.h"

namespace wtex::wavelet {
namespace {

const Wavelet kWavelets[] = {Wavelet::Db1, Wavelet::Db2, Wavelet::Db4};

// Tolerances relative to the tensor's peak magnitude (docs/stability.md):
// a few levels of 8-tap filters in fp32 stay near 1e-6 of the peak, in
// fp64 near 1e-15. PyWavelets' own tests use 6e-7 and 5e-11.
template <typename T>
constexpr double tolerance() {
  return sizeof(T) == 4 ? 4e-6 : 1e-13;
}

template <typename T>
Tensor<T> random_tensor(const Shape& shape, double scale, unsigned seed) {
  Tensor<T> t(shape);
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  for (size_t i = 0; i < t.size(); ++i) t[i] = static_cast<T>(scale * n(rng));
  return t;
}

template <typename T>
double peak(const Tensor<T>& t) {
  double m = 0;
  for (size_t i = 0; i < t.size(); ++i) m = std::max(m, std::fabs(double(t[i])));
  return m;
}

template <typename T>
double energy(const Tensor<T>& t) {
  // Sum of (x/s)² times s², s = peak: no overflow at 1e30 nor underflow at 1e-30.
  const double s = peak(t);
  if (s == 0) return 0;
  double e = 0;
  for (size_t i = 0; i < t.size(); ++i) e += (double(t[i]) / s) * (double(t[i]) / s);
  return e * s * s;
}

template <typename T>
bool all_finite(const Tensor<T>& t) {
  for (size_t i = 0; i < t.size(); ++i)
    if (!std::isfinite(t[i])) return false;
  return true;
}

template <typename T>
double max_diff(const Tensor<T>& a, const Tensor<T>& b) {
  EXPECT_EQ(a.shape(), b.shape());
  double m = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) m = std::max(m, std::fabs(double(a[i]) - double(b[i])));
  return m;
}

// Worst error / peak seen by check_round_trip, per precision (printed by the
// tests, so docs/stability.md can quote the margin to the tolerance).
template <typename T>
double& worst_round_trip() {
  static double w = 0;
  return w;
}

// Runs one case family and prints its worst error against the tolerance
// (docs/stability.md quotes these figures).
template <typename T>
void run_and_report(const char* name, void (*cases)()) {
  worst_round_trip<T>() = 0;
  cases();
  std::printf("%s (%s): worst reconstruction / fast-vs-reference error %.2e of the peak, tolerance %.0e\n", name,
              sizeof(T) == 4 ? "float32" : "float64", worst_round_trip<T>(), tolerance<T>());
}

// Forward + inverse with both implementations; returns the fast coefficients.
template <typename T>
Tensor<T> check_round_trip(const Tensor<T>& x, const TransformSpec& spec, Wavelet w, const std::string& what) {
  SCOPED_TRACE(what + " " + shape_to_string(x.shape()) + " " + wavelet_name(w));
  const double p = peak(x), tol = tolerance<T>() * p;
  auto fast = forward(x, spec, w, Implementation::Fast, 1);
  auto ref = forward(x, spec, w, Implementation::Reference);
  EXPECT_TRUE(fast.ok() && ref.ok());
  if (!fast.ok() || !ref.ok()) return Tensor<T>();
  EXPECT_TRUE(all_finite(fast.value()));
  EXPECT_LE(max_diff(fast.value(), ref.value()), tol);
  if (p > 0) worst_round_trip<T>() = std::max(worst_round_trip<T>(), max_diff(fast.value(), ref.value()) / p);
  // Parseval: with no padded axis the transform is orthonormal.
  if (padded_shape(spec) == spec.shape) {
    EXPECT_NEAR(energy(fast.value()), energy(x), 10 * tolerance<T>() * energy(x));
  }
  for (Implementation impl : {Implementation::Fast, Implementation::Reference}) {
    auto back = inverse(fast.value(), spec, w, impl, 1);
    EXPECT_TRUE(back.ok());
    if (!back.ok()) continue;
    EXPECT_TRUE(all_finite(back.value()));
    EXPECT_LE(max_diff(back.value(), x), tol) << "peak " << p;
    if (p > 0) worst_round_trip<T>() = std::max(worst_round_trip<T>(), max_diff(back.value(), x) / p);
  }
  return std::move(fast.value());
}

TransformSpec spec_for(const Shape& shape, int levels, bool periodic) {
  std::vector<int> axes;
  for (size_t a = 0; a < shape.size(); ++a) axes.push_back(int(a));
  auto s = make_spec(shape, axes, levels, /*pad_others=*/!periodic);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message());
  return s.ok() ? s.value() : TransformSpec{};
}

template <typename T>
void magnitudes() {
  // Each magnitude alone, then 1e-30 and 1e30 side by side in one tensor.
  const TransformSpec periodic = spec_for({4, 8, 36}, 2, true);
  const TransformSpec padded = spec_for({5, 7, 9}, 2, false);
  for (double scale : {1e-30, 1e-20, 1e-10, 1.0, 1e10, 1e20, 1e30})
    for (Wavelet w : kWavelets) {
      check_round_trip(random_tensor<T>(periodic.shape, scale, 1), periodic, w, "magnitude " + std::to_string(scale));
      check_round_trip(random_tensor<T>(padded.shape, scale, 2), padded, w, "magnitude " + std::to_string(scale));
    }
  Tensor<T> mixed = random_tensor<T>(periodic.shape, 1e-30, 3);
  for (size_t i = 0; i < mixed.size(); i += 7) mixed[i] = T(1e30 * (i % 2 ? 1 : -1));
  for (Wavelet w : kWavelets) check_round_trip(mixed, periodic, w, "mixed 1e-30 and 1e30");
}
TEST(WaveletStability, MagnitudesFrom1e_30To1e30Float) { run_and_report<float>("magnitudes", magnitudes<float>); }
TEST(WaveletStability, MagnitudesFrom1e_30To1e30Double) { run_and_report<double>("magnitudes", magnitudes<double>); }

template <typename T>
void constant_and_impulse() {
  const TransformSpec spec = spec_for({8, 8, 36}, 2, true);
  for (Wavelet w : kWavelets) {
    // A constant: every detail coefficient vanishes (to rounding), the
    // approximation band holds c · 2^(levels/2) per axis.
    Tensor<T> c(spec.shape);
    for (size_t i = 0; i < c.size(); ++i) c[i] = T(3.7);
    const Tensor<T> k = check_round_trip(c, spec, w, "constant");
    const double approx = 3.7 * std::pow(2.0, (2 + 2 + 2) / 2.0);
    // Approximation corner: the first n/4 entries along each axis (2 levels).
    for (size_t x = 0; x < 8; ++x)
      for (size_t y = 0; y < 8; ++y)
        for (size_t s = 0; s < 36; ++s) {
          const double v = double(k[(x * 8 + y) * 36 + s]);
          const bool corner = x < 2 && y < 2 && s < 9;
          if (corner) EXPECT_NEAR(v, approx, tolerance<T>() * approx);
          else EXPECT_NEAR(v, 0.0, tolerance<T>() * approx);
        }
    // Impulses at a corner, the centre and the last element: energy 1 kept.
    for (size_t at : {size_t(0), c.size() / 2 + 5, c.size() - 1}) {
      Tensor<T> d(spec.shape);
      d[at] = T(1);
      const Tensor<T> kd = check_round_trip(d, spec, w, "impulse");
      EXPECT_NEAR(energy(kd), 1.0, 10 * tolerance<T>());
    }
  }
}
TEST(WaveletStability, ConstantAndImpulseTensorsFloat) { run_and_report<float>("constant_and_impulse", constant_and_impulse<float>); }
TEST(WaveletStability, ConstantAndImpulseTensorsDouble) { run_and_report<double>("constant_and_impulse", constant_and_impulse<double>); }

template <typename T>
void small_odd_and_npot_axes() {
  const std::vector<Shape> shapes = {
      {1}, {2}, {3}, {1, 2, 3}, {3, 2, 1}, {2, 2}, {3, 3, 3},        // axes of length 1, 2, 3
      {5, 7, 9}, {3, 5, 7, 11}, {13, 1, 17},                       // odd
      {6, 10, 12}, {36, 12, 20}, {24, 40}, {100},                  // not powers of two
  };
  unsigned seed = 10;
  for (const Shape& s : shapes)
    for (bool periodic : {false, true})
      for (int levels : {1, 2, 3}) {
        // A periodic axis needs its length divisible by 2^levels.
        bool ok = true;
        for (size_t n : s)
          if (periodic && n > 1 && n % (size_t(1) << levels) != 0) ok = false;
        if (!ok) continue;
        const TransformSpec spec = spec_for(s, levels, periodic);
        for (Wavelet w : kWavelets) check_round_trip(random_tensor<T>(s, 1.0, seed++), spec, w, "small/odd/npot");
      }
}
TEST(WaveletStability, AxesOfLength1To3OddAndNonPowerOfTwoFloat) { run_and_report<float>("small_odd_and_npot_axes", small_odd_and_npot_axes<float>); }
TEST(WaveletStability, AxesOfLength1To3OddAndNonPowerOfTwoDouble) { run_and_report<double>("small_odd_and_npot_axes", small_odd_and_npot_axes<double>); }

template <typename T>
void rank8() {
  for (const Shape& s : {Shape{2, 2, 2, 2, 2, 2, 2, 2}, Shape{2, 4, 2, 2, 4, 2, 2, 4}})
    for (Wavelet w : kWavelets) check_round_trip(random_tensor<T>(s, 1.0, 20), spec_for(s, 1, true), w, "rank 8");
  const Shape odd{2, 3, 2, 1, 3, 2, 2, 5};
  for (Wavelet w : kWavelets) check_round_trip(random_tensor<T>(odd, 1.0, 21), spec_for(odd, 1, false), w, "rank 8 padded");
}
TEST(WaveletStability, Rank8Float) { run_and_report<float>("rank8", rank8<float>); }
TEST(WaveletStability, Rank8Double) { run_and_report<double>("rank8", rank8<double>); }

TEST(WaveletStability, Float32AgreesWithFloat64) {
  // Same (float-representable) input through both precisions: the float32
  // coefficients and reconstruction are within the float32 tolerance of the
  // float64 ones, for each extreme magnitude.
  double worst = 0;
  for (const Shape& s : {Shape{16, 16, 36}, Shape{5, 7, 9}, Shape{2, 4, 2, 2, 4, 2, 2, 4}})
    for (double scale : {1e-30, 1.0, 1e30})
      for (Wavelet w : kWavelets) {
        const bool periodic = s[0] != 5;
        const TransformSpec spec = spec_for(s, s.size() == 8 ? 1 : 2, periodic);
        const Tensor<float> xf = random_tensor<float>(s, scale, 30);
        Tensor<double> xd(s);
        for (size_t i = 0; i < xf.size(); ++i) xd[i] = xf[i];
        auto cf = forward(xf, spec, w);
        auto cd = forward(xd, spec, w);
        ASSERT_TRUE(cf.ok() && cd.ok());
        double m = 0;
        for (size_t i = 0; i < cf->size(); ++i) m = std::max(m, std::fabs(double((*cf)[i]) - (*cd)[i]));
        const double rel = m / peak(cd.value());
        worst = std::max(worst, rel);
        EXPECT_LE(rel, tolerance<float>()) << shape_to_string(s) << " " << wavelet_name(w) << " scale " << scale;
        auto bf = inverse(cf.value(), spec, w);
        ASSERT_TRUE(bf.ok());
        double mb = 0;
        for (size_t i = 0; i < xf.size(); ++i) mb = std::max(mb, std::fabs(double((*bf)[i]) - xd[i]));
        EXPECT_LE(mb / peak(xd), tolerance<float>());
      }
  std::printf("float32 vs float64 coefficients: worst error %.2e of the peak\n", worst);
}

}  // namespace
}  // namespace wtex::wavelet
