// --texel-density auto's building blocks: the footprint of a face in the
// views, the side chosen from it, and the packing of mixed sides.
#include "encoder/core/texel_density.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

using namespace wtex;
using namespace wtex::encoder;

namespace {

// One triangle in the z = 2 plane facing a camera at the origin looking
// down +z; fx = fy = 100 px per unit at z = 1, so 50 px per unit at z = 2.
Mesh one_triangle(float size, bool flipped = false) {
  Mesh m;
  m.positions = {{0, 0, 2}, {size, 0, 2}, {0, size, 2}};
  m.normals = {{0, 0, -1}, {0, 0, -1}, {0, 0, -1}};
  m.indices = flipped ? std::vector<uint32_t>{0, 1, 2} : std::vector<uint32_t>{0, 2, 1};
  return m;
}

const Intrinsics kCamera{100, 100, 320, 240, 640, 480};

TEST(TexelDensity, FootprintIsTheProjectedAreaOfTheBestView) {
  const Mesh mesh = one_triangle(0.4f);  // legs of 20 px: 200 px²
  const glm::dmat4 near_pose(1.0);
  glm::dmat4 far_pose(1.0);
  far_pose[3] = glm::dvec4(0, 0, 2, 1);  // twice as far: a quarter of the area
  auto fp = face_footprints_px(mesh, kCamera, {far_pose, near_pose});
  ASSERT_EQ(fp.size(), 1u);
  EXPECT_NEAR(fp[0], 200.0, 1e-4);  // 0.4f is not exact
  EXPECT_NEAR(face_footprints_px(mesh, kCamera, {far_pose})[0], 50.0, 1e-4);
}

TEST(TexelDensity, FootprintIsClippedToTheImage) {
  // Legs of 400 px from the principal point (320, 240): the image keeps
  // x' <= 320 and y' <= 240 of the triangle x' + y' <= 400, which is
  // 80,000 - 3,200 - 12,800 px².
  EXPECT_NEAR(face_footprints_px(one_triangle(8.0f), kCamera, {glm::dmat4(1.0)})[0], 64000.0, 1e-6);
}

TEST(TexelDensity, FootprintsDoNotDependOnTheThreadCount) {
  Mesh m;
  for (int i = 0; i < 3000; ++i) {
    // Triangles of many sizes across (and beyond) the image.
    const float x = -1.0f + 0.37f * static_cast<float>(i % 11), y = -0.8f + 0.29f * static_cast<float>(i % 7);
    const float s = 0.05f + 0.4f * static_cast<float>(i % 13);
    const uint32_t b = static_cast<uint32_t>(m.positions.size());
    m.positions.insert(m.positions.end(), {{x, y, 2}, {x + s, y, 2}, {x, y + s, 2}});
    m.indices.insert(m.indices.end(), {b, b + 2, b + 1});
  }
  m.normals.assign(m.positions.size(), glm::vec3(0, 0, -1));
  glm::dmat4 farther(1.0);
  farther[3] = glm::dvec4(0.3, 0, 1.5, 1);
  const std::vector<glm::dmat4> poses = {glm::dmat4(1.0), farther};
  const std::vector<double> one = face_footprints_px(m, kCamera, poses, 1);
  const std::vector<double> two = face_footprints_px(m, kCamera, poses, 2);
  EXPECT_EQ(one, two);
  EXPECT_GT(std::count_if(one.begin(), one.end(), [](double a) { return a > 0; }), 1000);
}

TEST(TexelDensity, UnseenFacesHaveNoFootprint) {
  const glm::dmat4 pose(1.0);
  EXPECT_EQ(face_footprints_px(one_triangle(0.4f, true), kCamera, {pose})[0], 0.0);  // turned away
  glm::dmat4 behind(1.0);
  behind[3] = glm::dvec4(0, 0, -5, 1);
  EXPECT_EQ(face_footprints_px(one_triangle(0.4f), kCamera, {behind})[0], 0.0);
  glm::dmat4 aside(1.0);
  aside[3] = glm::dvec4(100, 0, 0, 1);  // projects far right of the image
  EXPECT_EQ(face_footprints_px(one_triangle(0.4f), kCamera, {aside})[0], 0.0);
}

TEST(TexelDensity, SideGivesTheAskedUsedTexelsPerPixel) {
  // One texel per pixel.
  EXPECT_EQ(auto_patch_side(0.0, 1.0), 2);       // seen by no view: the minimum
  EXPECT_EQ(auto_patch_side(1.0, 1.0), 2);       // below the minimum's 3 texels
  EXPECT_EQ(auto_patch_side(136.0, 1.0), 16);    // exactly m(m+1)/2 for m = 16
  EXPECT_EQ(auto_patch_side(40.0, 1.0), 8);      // 36 texels is nearer than 136 on a log scale
  EXPECT_EQ(auto_patch_side(1e7, 1.0), 32);      // capped
  // The default, two: half the pixels for the same side.
  EXPECT_EQ(kDefaultTexelsPerPixel, 2.0);
  EXPECT_EQ(auto_patch_side(68.0), 16);
  EXPECT_EQ(auto_patch_side(40.0), 16);          // 80 texels: 136 is nearer than 36 on a log scale
  EXPECT_EQ(auto_patch_side(1.0), 2);            // a million-face scan's pixel a face keeps the minimum
  EXPECT_EQ(auto_patch_side(0.0), 2);
  // Four: a quarter.
  EXPECT_EQ(auto_patch_side(34.0, 4.0), 16);
  const std::vector<uint32_t> sides = auto_patch_sides({1.0, 40.0, 1e7}, 1.0);
  EXPECT_EQ(sides, (std::vector<uint32_t>{2, 8, 32}));
}

TEST(TexelDensity, MixedAtlasPacksWithoutOverlapInsideTheAtlas) {
  std::vector<uint32_t> sides;
  for (int i = 0; i < 97; ++i) sides.push_back(2u << (i * 7 % 5));  // 2..32, interleaved
  auto a = pack_mixed_atlas(sides);
  ASSERT_TRUE(a.ok()) << a.error().message();
  EXPECT_EQ(a->largest, 32u);
  std::vector<int> owner(size_t{a->width} * a->height, -1);
  for (size_t f = 0; f < sides.size(); ++f) {
    const glm::uvec2 o = a->origins[f];
    ASSERT_EQ(o.x % sides[f], 0u);
    ASSERT_EQ(o.y % sides[f], 0u);
    ASSERT_LE(o.x + sides[f], a->width);
    ASSERT_LE(o.y + sides[f], a->height);
    for (uint32_t y = o.y; y < o.y + sides[f]; ++y)
      for (uint32_t x = o.x; x < o.x + sides[f]; ++x) {
        ASSERT_EQ(owner[size_t{y} * a->width + x], -1) << "faces " << owner[size_t{y} * a->width + x] << " and " << f;
        owner[size_t{y} * a->width + x] = static_cast<int>(f);
      }
  }
  EXPECT_EQ(used_texel_count({2, 16}), 3u + 136u);
  EXPECT_FALSE(pack_mixed_atlas({4, 6}).ok());
  EXPECT_FALSE(pack_mixed_atlas({}).ok());
}

}  // namespace
