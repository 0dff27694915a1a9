#include "common/image/srgb.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(Srgb, EndpointsAreExact) {
  EXPECT_EQ(wtex::srgb_to_linear(0.0f), 0.0f);
  EXPECT_EQ(wtex::srgb_to_linear(1.0f), 1.0f);
  EXPECT_EQ(wtex::linear_to_srgb(0.0f), 0.0f);
  EXPECT_EQ(wtex::linear_to_srgb(1.0f), 1.0f);
}

TEST(Srgb, Code188DecodesToAboutHalf) {
  // ((188/255 + 0.055) / 1.055)^2.4, computed independently in double.
  const double expected = std::pow((188.0 / 255.0 + 0.055) / 1.055, 2.4);
  EXPECT_NEAR(expected, 0.5029, 1e-4);
  EXPECT_NEAR(wtex::srgb_to_linear(188.0f / 255.0f), expected, 1e-6);
}

TEST(Srgb, LinearSegmentBelowThreshold) {
  // Below 0.04045 the curve is the straight line e / 12.92.
  EXPECT_NEAR(wtex::srgb_to_linear(0.04f), 0.04 / 12.92, 1e-9);
  EXPECT_NEAR(wtex::linear_to_srgb(0.003f), 0.003 * 12.92, 1e-7);
}

TEST(Srgb, InverseRoundTripsOnEvery8BitCode) {
  for (int code = 0; code <= 255; ++code) {
    const float e = static_cast<float>(code) / 255.0f;
    const float back = wtex::linear_to_srgb(wtex::srgb_to_linear(e));
    EXPECT_NEAR(back, e, 1e-6) << "code " << code;
  }
}

TEST(Srgb, ClampsOutOfRange) {
  EXPECT_EQ(wtex::srgb_to_linear(-0.5f), 0.0f);
  EXPECT_EQ(wtex::srgb_to_linear(2.0f), 1.0f);
  EXPECT_EQ(wtex::linear_to_srgb(7.0f), 1.0f);
}

}  // namespace
