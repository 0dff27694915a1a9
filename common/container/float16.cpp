#include "common/container/float16.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace wtex::container {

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

CoefficientSet float16_rounded_coefficients(const CoefficientsView& cv, Float16Rounding* stats) {
  CoefficientSet set;
  set.encoding = EntryEncoding::Float32;
  set.channels = cv.channels();
  set.decomposition = cv.decomposition();  // the layout the positions refer to
  set.axes = cv.axes();
  set.blocks.reserve(cv.block_count());
  for (size_t b = 0; b < cv.block_count(); ++b) {
    const BlockInfo info = cv.block(b);
    CoefficientBlock block;
    block.face = info.face;
    block.channel = info.channel;
    block.scale = 1.0f;  // values are stored dequantized, as the fp16 decode packs them
    block.indices.reserve(info.entry_count);
    block.values.reserve(info.entry_count);
    for (uint64_t i = info.first_entry; i < info.first_entry + info.entry_count; ++i) {
      const float exact = cv.entry_value(info, i);
      bool clamped = false;
      const float h = round_to_float16(exact, &clamped);
      block.indices.push_back(cv.entry_index(i));
      block.values.push_back(h);
      if (stats) {
        ++stats->coefficients;
        stats->clamped += clamped;
        stats->flushed_zero += exact != 0.f && h == 0.f;
        stats->max_abs_error = std::max(stats->max_abs_error, std::fabs(double(exact) - double(h)));
      }
    }
    set.blocks.push_back(std::move(block));
  }
  return set;
}

}  // namespace wtex::container
