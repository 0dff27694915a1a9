// The float16 rounding behind the precision knob and the runtime fp16 path: round to nearest even at
// binary16's spacing, clamped (not Inf) beyond its range.
#include <cmath>

#include <gtest/gtest.h>

#include "common/container/float16.h"

namespace {
using wtex::container::round_to_float16;

TEST(Float16Rounding, RepresentableValuesStay) {
  for (float v : {0.f, 1.f, -1.f, 0.5f, 1024.f, 65504.f, -65504.f, std::ldexp(1.f, -14), std::ldexp(1.f, -24)})
    EXPECT_EQ(round_to_float16(v), v) << v;
}

TEST(Float16Rounding, NormalsKeepElevenBitsTiesToEven) {
  const float ulp1 = std::ldexp(1.f, -10);  // spacing of halves in [1, 2)
  EXPECT_EQ(round_to_float16(1.f + 0.49f * ulp1), 1.f);
  EXPECT_EQ(round_to_float16(1.f + 0.51f * ulp1), 1.f + ulp1);
  EXPECT_EQ(round_to_float16(1.f + 0.5f * ulp1), 1.f);                // tie: to the even mantissa
  EXPECT_EQ(round_to_float16(1.f + 1.5f * ulp1), 1.f + 2.f * ulp1);  // tie: to the even mantissa
  EXPECT_EQ(round_to_float16(-(1.f + 0.51f * ulp1)), -(1.f + ulp1));
  // Relative error of any normal value is at most half a unit in the 11th bit.
  for (float v = 1e-4f; v < 6e4f; v *= 1.37f) {
    const float h = round_to_float16(v);
    EXPECT_LE(std::fabs(h - v), std::ldexp(std::fabs(v), -11) * 1.0001f) << v;
  }
}

TEST(Float16Rounding, SubnormalsHaveFixedSpacing) {
  const float tiny = std::ldexp(1.f, -24);
  EXPECT_EQ(round_to_float16(0.4f * tiny), 0.f);
  EXPECT_EQ(round_to_float16(0.6f * tiny), tiny);
  EXPECT_EQ(round_to_float16(3.3f * tiny), 3.f * tiny);
}

TEST(Float16Rounding, OverflowIsClampedAndFlagged) {
  bool clamped = false;
  EXPECT_EQ(round_to_float16(1e6f, &clamped), 65504.f);
  EXPECT_TRUE(clamped);
  clamped = false;
  EXPECT_EQ(round_to_float16(-65519.f, &clamped), -65504.f);  // rounds to 65504 itself: in range
  EXPECT_FALSE(clamped);
  EXPECT_EQ(round_to_float16(65530.f, &clamped), 65504.f);  // would round to 65536: clamped
  EXPECT_TRUE(clamped);
  EXPECT_TRUE(std::isnan(round_to_float16(std::nanf(""))));
}

}  // namespace
