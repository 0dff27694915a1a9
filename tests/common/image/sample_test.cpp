#include "common/image/sample.h"

#include <gtest/gtest.h>

namespace {

TEST(Sample, PixelCentresReturnPixelValuesAndMidpointsAverage) {
  wtex::ImageF img(2, 2, 3);
  // Red channel: 0, 1 on the top row; 2, 3 on the bottom row.
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) img.at(x, y, 0) = static_cast<float>(y * 2 + x);
  EXPECT_FLOAT_EQ(wtex::sample_rgb_bilinear_repeat(img, 0.25f, 0.25f)[0], 0.0f);
  EXPECT_FLOAT_EQ(wtex::sample_rgb_bilinear_repeat(img, 0.75f, 0.25f)[0], 1.0f);
  EXPECT_FLOAT_EQ(wtex::sample_rgb_bilinear_repeat(img, 0.25f, 0.75f)[0], 2.0f);  // v grows downward
  EXPECT_FLOAT_EQ(wtex::sample_rgb_bilinear_repeat(img, 0.5f, 0.5f)[0], 1.5f);
  // REPEAT: u + 1 is the same place.
  EXPECT_FLOAT_EQ(wtex::sample_rgb_bilinear_repeat(img, 1.75f, -0.75f)[0], 1.0f);
}

TEST(Sample, GrayIsReplicated) {
  wtex::ImageF img(1, 1, 1, 0.3f);
  const auto rgb = wtex::sample_rgb_bilinear_repeat(img, 0.2f, 0.9f);
  EXPECT_FLOAT_EQ(rgb[0], 0.3f);
  EXPECT_FLOAT_EQ(rgb[1], 0.3f);
  EXPECT_FLOAT_EQ(rgb[2], 0.3f);
}

}  // namespace
