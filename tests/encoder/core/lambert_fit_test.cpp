#include "encoder/core/lambert_fit.h"

#include <gtest/gtest.h>

using namespace wtex::encoder;

TEST(LambertFit, RecoversAlbedoExactlyFromNoiseFreeSamples) {
  LambertAccumulator acc;
  const glm::vec3 kd(0.2f, 0.5f, 0.8f);
  for (float c : {0.2f, 0.5f, 0.9f, 1.0f}) acc.add(kd * c, glm::vec3(c));
  LambertTexel t = solve_lambert(acc);
  ASSERT_TRUE(t.measured);
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(t.kd[ch], kd[ch], 1e-6f);
}

TEST(LambertFit, BlackAndUnlitTexelsGiveZeroNotNaN) {
  LambertAccumulator black;
  black.add(glm::vec3(0.0f), glm::vec3(0.7f));
  EXPECT_EQ(solve_lambert(black).kd, glm::vec3(0.0f));
  LambertAccumulator unlit;
  unlit.add(glm::vec3(0.1f), glm::vec3(0.0f));
  EXPECT_EQ(solve_lambert(unlit).kd, glm::vec3(0.0f));
  EXPECT_FALSE(solve_lambert(LambertAccumulator{}).measured);
}

TEST(LambertFit, FillsUnmeasuredTexelsFromNeighboursAndEmptyPatchesFromTheMean) {
  const int m = 4;
  std::vector<LambertTexel> t(2 * m * m);
  std::vector<bool> usable(2 * m * m, true);
  t[0].kd = glm::vec3(1.0f);
  t[0].measured = true;
  t[5].kd = glm::vec3(0.5f);
  t[5].measured = true;
  size_t filled = fill_unmeasured_texels(t, usable, m);
  EXPECT_EQ(filled, 2u * m * m - 2);
  for (int i = 0; i < m * m; ++i) {
    EXPECT_GE(t[i].kd.x, 0.5f - 1e-6f);
    EXPECT_LE(t[i].kd.x, 1.0f + 1e-6f);
  }
  // The second patch has nothing measured: global mean 0.75.
  for (int i = m * m; i < 2 * m * m; ++i) EXPECT_NEAR(t[i].kd.x, 0.75f, 1e-6f);
}

