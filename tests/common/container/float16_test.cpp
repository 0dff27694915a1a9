// The binary16 conversions of the --precision fp16 decode
// (common/container/float16.h, Imath underneath): every half round-trips,
// rounding is to nearest even at normal and subnormal spacing, the half
// range's edge clamps instead of reaching Inf, NaN and -0 keep what they are.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/container/float16.h"

namespace {

using wtex::container::float16_bits;
using wtex::container::float16_value;

TEST(Float16, EveryFiniteHalfRoundTrips) {
  for (uint32_t h = 0; h <= 0xFFFF; ++h) {
    const bool finite = ((h >> 10) & 0x1F) != 0x1F;
    if (!finite) continue;
    bool clamped = false;
    EXPECT_EQ(float16_bits(float16_value(uint16_t(h)), &clamped), h) << std::hex << h;
    EXPECT_FALSE(clamped) << std::hex << h;
  }
}

TEST(Float16, RoundsToNearestEven) {
  // 1 + 2^-11 is half-way between 1 and 1 + 2^-10: to the even 1.
  EXPECT_EQ(float16_bits(1.0f + std::ldexp(1.0f, -11)), 0x3C00);
  // 1 + 3 * 2^-11 is half-way between 1 + 2^-10 (odd) and 1 + 2^-9: up.
  EXPECT_EQ(float16_bits(1.0f + 3 * std::ldexp(1.0f, -11)), 0x3C02);
  // Subnormals: 2^-25 is half-way between 0 and 2^-24 (to 0); a bit more rounds up.
  EXPECT_EQ(float16_bits(std::ldexp(1.0f, -25)), 0x0000);
  EXPECT_EQ(float16_bits(std::ldexp(1.0f, -25) * 1.0001f), 0x0001);
  EXPECT_EQ(float16_value(0x0001), std::ldexp(1.0f, -24));
}

TEST(Float16, TheRangeEdgeClampsAndSpecialsKeep) {
  bool clamped = false;
  EXPECT_EQ(float16_bits(65519.0f, &clamped), 0x7BFF);  // below half-way: rounds to 65504
  EXPECT_FALSE(clamped);
  EXPECT_EQ(float16_bits(65520.0f, &clamped), 0x7BFF);
  EXPECT_TRUE(clamped);
  clamped = false;
  EXPECT_EQ(float16_bits(-std::numeric_limits<float>::infinity(), &clamped), 0xFBFF);
  EXPECT_TRUE(clamped);
  EXPECT_EQ(float16_bits(std::nanf("")), 0x7E00);
  EXPECT_EQ(float16_bits(-0.0f), 0x8000);
  EXPECT_TRUE(std::isnan(float16_value(0x7E00)));
  EXPECT_EQ(float16_value(0x7BFF), wtex::container::kMaxFloat16);
}

}  // namespace
