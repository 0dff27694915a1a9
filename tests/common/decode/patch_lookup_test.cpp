// The clamped patch-bilinear lookup and the point-light loop of
// common/decode, which wtex-eval and the runtime's CPU reference share.
#include <array>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "common/decode/patch_lookup.h"
#include "common/decode/point_light_shading.h"

namespace {
using namespace wtex;

// A 4×4 patch whose texel (x, y) holds 10 x + y: bilinear reproduces it
// exactly inside, where the footprint is not clamped.
float ramp(int x, int y) { return 10.0f * float(x) + float(y); }

TEST(PatchLookup, ReproducesALinearFieldAtAndBetweenTexelCentres) {
  EXPECT_FLOAT_EQ(decode::patch_bilinear(4, 1.5f, 2.5f, ramp), ramp(1, 2));  // a texel centre
  EXPECT_FLOAT_EQ(decode::patch_bilinear(4, 2.0f, 1.0f, ramp), 10.0f * 1.5f + 0.5f);
  EXPECT_FLOAT_EQ(decode::patch_bilinear(4, 3.25f, 1.75f, ramp), 10.0f * 2.75f + 1.25f);
}

TEST(PatchLookup, ClampsToThePatchSoEdgesNeverReadTheNeighbour) {
  // Outside the first and last texel centres the lookup holds the edge value.
  EXPECT_FLOAT_EQ(decode::patch_bilinear(4, 0.0f, 0.0f, ramp), ramp(0, 0));
  EXPECT_FLOAT_EQ(decode::patch_bilinear(4, 4.0f, 4.0f, ramp), ramp(3, 3));
  EXPECT_FLOAT_EQ(decode::patch_bilinear(4, -7.0f, 9.0f, ramp), ramp(0, 3));
  // Every texel read lies inside the patch, even at its far edge, where the
  // second tap sits on the last texel with weight 1.
  const decode::PatchFootprint far = decode::patch_footprint(4, 4.0f, 4.0f);
  EXPECT_EQ(far.x0, 2);
  EXPECT_EQ(far.y0, 2);
  EXPECT_FLOAT_EQ(far.ax, 1.0f);
  EXPECT_FLOAT_EQ(far.ay, 1.0f);
  for (float u : {-1.0f, 0.0f, 0.7f, 1.9f, 2.0f, 3.99f, 4.0f, 50.0f}) {
    const decode::PatchFootprint p = decode::patch_footprint(2, u, u);
    EXPECT_EQ(p.x0, 0) << u;  // m = 2: the one footprint there is
    EXPECT_GE(p.ax, 0.0f) << u;
    EXPECT_LE(p.ax, 1.0f) << u;
  }
}

TEST(PatchLookup, BlendsVectorsChannelByChannel) {
  const glm::vec3 v = decode::patch_bilinear(4, 2.0f, 2.0f, [](int x, int y) {
    return glm::vec3(ramp(x, y), 1.0f, -ramp(x, y));
  });
  EXPECT_FLOAT_EQ(v.x, 16.5f);
  EXPECT_FLOAT_EQ(v.y, 1.0f);
  EXPECT_FLOAT_EQ(v.z, -16.5f);
}

decode::Lobe simple_lobe() {
  decode::Lobe lobe;
  lobe.model = container::SpecularModel::SimplifiedTorranceSparrow;
  lobe.ks = {0.5f, 0.25f, 0.0f};
  lobe.sigma = 0.2f;
  return lobe;
}

TEST(PointLightShading, LambertHeadOnIsTheAlbedoTimesTheIntensity) {
  const glm::vec3 n(0, 0, 1), v(0, 0, 1), kd(0.5f, 0.25f, 1.0f);
  const std::vector<decode::ShadingLight> lights = {{glm::vec3(0, 0, 3), glm::vec3(2.0f)}};
  const decode::PointReflection r = decode::reflect_point_lights(glm::vec3(0.0f), n, v, kd, decode::Lobe{}, lights);
  EXPECT_FLOAT_EQ(r.diffuse.x, 1.0f);
  EXPECT_FLOAT_EQ(r.diffuse.y, 0.5f);
  EXPECT_FLOAT_EQ(r.diffuse.z, 2.0f);
  EXPECT_EQ(r.specular, glm::vec3(0.0f));  // no lobe
}

TEST(PointLightShading, LightsAddUpAndTheBackSeesNothing) {
  const glm::vec3 p(0.0f), n(0, 0, 1), v = glm::normalize(glm::vec3(0.2f, 0.1f, 1.0f)), kd(0.4f);
  const decode::ShadingLight a{glm::vec3(1, 0, 2), glm::vec3(1.0f)}, b{glm::vec3(-1, 1, 1), glm::vec3(0.5f, 1.0f, 2.0f)};
  const decode::Lobe lobe = simple_lobe();
  const std::vector<decode::ShadingLight> both = {a, b}, only_a = {a}, only_b = {b};
  const auto ra = decode::reflect_point_lights(p, n, v, kd, lobe, only_a);
  const auto rb = decode::reflect_point_lights(p, n, v, kd, lobe, only_b);
  const auto rab = decode::reflect_point_lights(p, n, v, kd, lobe, both);
  for (int c = 0; c < 3; ++c) {
    EXPECT_FLOAT_EQ(rab.diffuse[c], ra.diffuse[c] + rb.diffuse[c]);
    EXPECT_FLOAT_EQ(rab.specular[c], ra.specular[c] + rb.specular[c]);
  }
  EXPECT_GT(ra.specular.x, 0.0f);
  EXPECT_EQ(ra.specular.z, 0.0f);  // K_s = 0 in that channel
  // Seen from behind, or lit from behind: nothing.
  const auto back = decode::reflect_point_lights(p, n, -v, kd, lobe, both);
  EXPECT_EQ(back.diffuse, glm::vec3(0.0f));
  EXPECT_EQ(back.specular, glm::vec3(0.0f));
  const std::vector<decode::ShadingLight> below = {{glm::vec3(0, 0, -2), glm::vec3(1.0f)}};
  EXPECT_EQ(decode::reflect_point_lights(p, n, v, kd, lobe, below).diffuse, glm::vec3(0.0f));
  // A light at the point has no direction and adds nothing (no NaN).
  const std::vector<decode::ShadingLight> at_point = {{p, glm::vec3(1.0f)}};
  EXPECT_EQ(decode::reflect_point_lights(p, n, v, kd, lobe, at_point).diffuse, glm::vec3(0.0f));
}

}  // namespace
