#include "common/container/float16.h"

#include <algorithm>
#include <cmath>

#include <Imath/half.h>

namespace wtex::container {

uint16_t float16_bits(float v, bool* clamped) {
  if (std::isnan(v)) return 0x7E00;  // one quiet NaN, whatever the payload
  // IEEE rounding (and Imath) sends |v| >= 65520, half-way from 65504 to
  // 2^16, to Inf: clamped to the largest finite half instead.
  if (std::fabs(v) >= 65520.0f) {
    if (clamped) *clamped = true;
    return std::signbit(v) ? 0xFBFF : 0x7BFF;  // -+65504
  }
  // Round to nearest even, subnormals included (Imath's conversion, the
  // one OpenEXR writes halves with).
  return imath_float_to_half(v);
}

float float16_value(uint16_t bits) { return imath_half_to_float(bits); }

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
