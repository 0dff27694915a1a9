// The float <-> binary16 conversions before and after they moved to Imath
// (common/container/float16.cpp), in one run: first that both give the same
// bits for every one of the 2^32 floats and the same value for every one of
// the 2^16 halves, then the time of each on the runtime's two uses: packing
// coefficients to half (runtime/grouped_entries.cpp, once per budget) and
// reading back an RGBA16F frame (runtime/frame_renderer.cpp, per pixel).
//   build/release/bin/bench_float16 [VALUES [STRIDE]]
// VALUES (default 2^24) are timed; STRIDE (default 1: all 2^32) is the step
// between the float bit patterns compared.
// Figures: docs/performance.md, "Float16 conversions".
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "common/container/float16.h"

namespace {

// The hand-written conversion the library replaced, kept as the baseline.
namespace before {
uint16_t float16_bits(float v, bool* clamped) {
  if (std::isnan(v)) return 0x7E00;
  const uint16_t sign = std::signbit(v) ? 0x8000 : 0;
  const float a = std::fabs(v);
  // IEEE rounding sends |v| >= 65520 (half-way from 65504 to 2^16) to Inf.
  if (a >= 65520.0f) {
    if (clamped) *clamped = true;
    return sign | 0x7BFF;  // 65504
  }
  if (a == 0.0f) return sign;
  int e = 0;
  std::frexp(a, &e);  // a = f 2^e, 0.5 <= f < 1 (a > 0)
  // Half keeps 11 significant bits down to 2^-14 and a fixed spacing of
  // 2^-24 below (subnormals). a / spacing has at most 24 significant bits, so
  // nearbyint (round half to even in the default mode) rounds it exactly.
  const int spacing = std::max(e - 11, -24);
  uint32_t q = static_cast<uint32_t>(std::nearbyint(std::ldexp(a, -spacing)));  // <= 2^11
  if (spacing == -24) return sign | uint16_t(q);  // subnormal; q = 1024 is the smallest normal's bits
  int exponent = spacing + 25;  // biased: a normal half is q 2^(E - 25), 1024 <= q < 2048
  if (q == 2048) {              // rounded up to the next power of two
    q = 1024;
    ++exponent;
  }
  // a < 65520 keeps exponent <= 30 (65504 = 2047 · 2^5).
  return sign | uint16_t(exponent << 10) | uint16_t(q - 1024);
}

float float16_value(uint16_t bits) {
  const float sign = (bits & 0x8000) ? -1.0f : 1.0f;
  const int exponent = (bits >> 10) & 0x1F;
  const int mantissa = bits & 0x3FF;
  if (exponent == 0) return sign * std::ldexp(float(mantissa), -24);  // zero and subnormals
  if (exponent == 31) return mantissa ? std::nanf("") : sign * INFINITY;
  return sign * std::ldexp(float(1024 + mantissa), exponent - 25);
}

}  // namespace before

uint32_t bits_of(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

// Every stride-th float bit pattern: the same half bits and the same clamp
// flag. Returns the mismatches.
uint64_t compare_floats(uint64_t stride) {
  uint64_t mismatches = 0;
  for (uint64_t u = 0; u <= 0xFFFFFFFFull; u += stride) {
    float f;
    const uint32_t w = uint32_t(u);
    std::memcpy(&f, &w, 4);
    bool ca = false, cb = false;
    const uint16_t a = before::float16_bits(f, &ca), b = wtex::container::float16_bits(f, &cb);
    if (a != b || ca != cb) {
      if (mismatches < 5) std::printf("  float 0x%08x: before 0x%04x, Imath 0x%04x\n", w, a, b);
      ++mismatches;
    }
  }
  return mismatches;
}

// Every half: the same float (bit for bit; any NaN matches any NaN).
uint64_t compare_every_half() {
  uint64_t mismatches = 0;
  for (uint32_t h = 0; h <= 0xFFFF; ++h) {
    const float a = before::float16_value(uint16_t(h)), b = wtex::container::float16_value(uint16_t(h));
    if (!(std::isnan(a) && std::isnan(b)) && bits_of(a) != bits_of(b)) ++mismatches;
  }
  return mismatches;
}

// The best of five runs of fn, in ns per value (n > 0).
template <typename F>
double best_ns(size_t n, F fn) {
  double best = 1e300;
  for (int run = 0; run < 5; ++run) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, s);
  }
  return best * 1e9 / double(n);
}

}  // namespace

int main(int argc, char** argv) {
  const size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : size_t(1) << 24;
  const uint64_t stride = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  if (n == 0 || stride == 0) {
    std::fprintf(stderr, "usage: bench_float16 [VALUES > 0 [STRIDE > 0]]\n");
    return 1;
  }
  const uint64_t float_miss = compare_floats(stride), half_miss = compare_every_half();
  // The count of compared patterns divides by stride, which is > 0 (checked above).
  std::printf("agreement: %llu of the %llu floats compared (every %llu-th bit pattern) and %llu of the 2^16 halves "
              "differ\n",
              static_cast<unsigned long long>(float_miss), static_cast<unsigned long long>((0xFFFFFFFFull / stride) + 1),
              static_cast<unsigned long long>(stride), static_cast<unsigned long long>(half_miss));
  // Coefficient-like values: mostly small, signed, a few beyond the half range.
  std::mt19937 rng(7);
  std::normal_distribution<float> normal(0.0f, 8.0f);
  std::vector<float> values(n);
  for (size_t i = 0; i < n; ++i) values[i] = (i % 100000 == 0) ? 1e6f : normal(rng);
  std::vector<uint16_t> halves(n);
  std::vector<float> back(n);
  uint64_t clamped = 0;
  const double pack_before = best_ns(n, [&] {
    for (size_t i = 0; i < n; ++i) {
      bool c = false;
      halves[i] = before::float16_bits(values[i], &c);
      clamped += c;
    }
  });
  const double pack_after = best_ns(n, [&] {
    for (size_t i = 0; i < n; ++i) {
      bool c = false;
      halves[i] = wtex::container::float16_bits(values[i], &c);
      clamped += c;
    }
  });
  const double read_before = best_ns(n, [&] {
    for (size_t i = 0; i < n; ++i) back[i] = before::float16_value(halves[i]);
  });
  const double read_after = best_ns(n, [&] {
    for (size_t i = 0; i < n; ++i) back[i] = wtex::container::float16_value(halves[i]);
  });
  double checksum = 0;  // keeps the loops' results alive
  for (size_t i = 0; i < n; i += 4096) checksum += back[i];
  std::printf("%zu values (%llu clamped over the runs, checksum %.3f)\n", n,
              static_cast<unsigned long long>(clamped), checksum);
  std::printf("%-22s %12s %12s\n", "ns per value", "hand-written", "Imath");
  std::printf("%-22s %12.2f %12.2f\n", "float -> half (pack)", pack_before, pack_after);
  std::printf("%-22s %12.2f %12.2f\n", "half -> float (read)", read_before, read_after);
  return float_miss == 0 && half_miss == 0 ? 0 : 1;
}
