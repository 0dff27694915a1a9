#include "encoder/core/atlas.h"

#include <gtest/gtest.h>

#include <set>

#include "encoder/core/texel_geometry.h"

using namespace wtex::encoder;

TEST(Atlas, PacksEveryFaceInsideTheAtlasWithoutOverlap) {
  auto a = make_atlas_layout(4212, 16);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->columns, 65);
  EXPECT_GE(static_cast<size_t>(a->columns) * a->rows, 4212u);
  std::set<std::pair<int, int>> seen;
  for (size_t f = 0; f < 4212; ++f) {
    auto o = a->patch_origin(f);
    ASSERT_LE(o.x + 16, a->width());
    ASSERT_LE(o.y + 16, a->height());
    ASSERT_TRUE(seen.insert({o.x, o.y}).second);
  }
}

TEST(Atlas, RejectsBadSizes) {
  EXPECT_FALSE(make_atlas_layout(0, 16).ok());
  EXPECT_FALSE(make_atlas_layout(10, 1).ok());
}

TEST(Atlas, UsedHalfHasMTimesMPlusOneOverTwoTexels) {
  for (int m : {2, 8, 16, 32}) {
    size_t used = 0;
    for (int y = 0; y < m; ++y)
      for (int x = 0; x < m; ++x) used += texel_in_triangle(x, y, m);
    EXPECT_EQ(used, used_texels_per_patch(m));
  }
}

TEST(Atlas, MirrorPartnerIsUsedAndReflectsAcrossAntiDiagonal) {
  const int m = 16;
  for (int y = 0; y < m; ++y)
    for (int x = 0; x < m; ++x) {
      auto p = mirror_texel(x, y, m);
      EXPECT_TRUE(texel_in_triangle(p.x, p.y, m));
      if (!texel_in_triangle(x, y, m)) {
        // Same distance from the anti-diagonal, on the other side.
        EXPECT_EQ((x + y) - (m - 1), (m - 1) - (p.x + p.y));
        // Applying the reflection twice returns to the start.
        EXPECT_EQ(m - 1 - p.y, x);
        EXPECT_EQ(m - 1 - p.x, y);
      }
    }
}

TEST(TexelGeometry, UsedTexelCentresLieInsideTheTriangle) {
  wtex::Mesh mesh;
  mesh.positions = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  mesh.indices = {0, 1, 2};
  auto atlas = make_atlas_layout(1, 8);
  ASSERT_TRUE(atlas.ok());
  TexelGeometry g = compute_texel_geometry(mesh, *atlas);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const size_t i = g.index(0, x, y);
      const glm::vec3 p = g.position[i];
      // Inside: p.x/2 + p.y <= 1 for this triangle.
      EXPECT_LE(p.x / 2 + p.y, 1.0f + 1e-6f);
      EXPECT_EQ(g.usable(i), texel_in_triangle(x, y, 8));
      EXPECT_NEAR(g.normal[i].z, 1.0f, 1e-6f);
    }
}

TEST(TexelGeometry, ZeroAreaFaceAndCancellingNormalsAreFlaggedNotNaN) {
  wtex::Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};  // collinear: zero area
  mesh.normals = {{0, 0, 1}, {0, 0, -1}, {0, 0, 1}};
  mesh.indices = {0, 1, 2};
  auto atlas = make_atlas_layout(1, 4);
  ASSERT_TRUE(atlas.ok());
  TexelGeometry g = compute_texel_geometry(mesh, *atlas);
  for (size_t i = 0; i < g.position.size(); ++i) {
    EXPECT_FALSE(g.usable(i));
    EXPECT_TRUE(std::isfinite(g.normal[i].x) && std::isfinite(g.normal[i].y) && std::isfinite(g.normal[i].z));
  }
}

TEST(Atlas, EqualSidesGiveTheLayoutOfOneSide) {
  auto a = make_atlas_layout(std::vector<uint32_t>(300, 16));
  ASSERT_TRUE(a.ok());
  EXPECT_FALSE(a->mixed());
  EXPECT_EQ(a->patch_size, 16);
  EXPECT_EQ(a->albedo_tile(), 16);
  EXPECT_EQ(a->width(), make_atlas_layout(300, 16)->width());
  EXPECT_EQ(a->first_texel(299), 299u * 256);
}

TEST(Atlas, EqualSmallSidesShareAlbedoSquaresInFaceOrder) {
  // 300 faces of side 2: 64 per 16 x 16 cell, consecutive faces side by side.
  auto a = make_atlas_layout(std::vector<uint32_t>(300, 2));
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(a->mixed());
  EXPECT_EQ(a->patch_size, 2);
  EXPECT_EQ(a->albedo_tile(), kMinPackingCell);
  EXPECT_EQ(a->width() % kMinPackingCell, 0);
  EXPECT_EQ(a->height() % kMinPackingCell, 0);
  EXPECT_EQ(a->first_texel(299), 299u * 4);
  // Face 1 is face 0's Morton neighbour, inside the same cell.
  EXPECT_EQ(a->patch_origin(0), glm::ivec2(0, 0));
  EXPECT_EQ(a->patch_origin(1), glm::ivec2(2, 0));
  EXPECT_EQ(a->patch_origin(2), glm::ivec2(0, 2));
  EXPECT_EQ(a->patch_origin(64), glm::ivec2(16, 0));
}

TEST(Atlas, MixedSidesEachOwnTheirTexelsAndPatch) {
  const std::vector<uint32_t> sides{2, 16, 4, 8, 2, 32, 4};
  auto a = make_atlas_layout(sides);
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(a->mixed());
  EXPECT_EQ(a->patch_size, 32);
  size_t first = 0;
  std::set<std::pair<int, int>> taken;  // every atlas texel at most once
  for (size_t f = 0; f < sides.size(); ++f) {
    const int m = a->side(f);
    EXPECT_EQ(m, static_cast<int>(sides[f]));
    EXPECT_EQ(a->first_texel(f), first) << "face " << f;
    first += sides[f] * sides[f];
    const glm::ivec2 o = a->patch_origin(f);
    ASSERT_LE(o.x + m, a->width());
    ASSERT_LE(o.y + m, a->height());
    for (int y = 0; y < m; ++y)
      for (int x = 0; x < m; ++x) ASSERT_TRUE(taken.insert({o.x + x, o.y + y}).second) << "face " << f;
  }
  EXPECT_EQ(a->texel_count(), first);
  EXPECT_FALSE(make_atlas_layout(std::vector<uint32_t>{2, 3}).ok());  // not a power of two
}

TEST(Atlas, MixedGeometryPlacesEachFacesTexelsAtItsOwnBarycentres) {
  wtex::Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  auto a = make_atlas_layout(std::vector<uint32_t>{4, 2});
  ASSERT_TRUE(a.ok());
  const TexelGeometry g = compute_texel_geometry(mesh, a.value());
  ASSERT_EQ(g.position.size(), 16u + 4u);
  // Face 1 (v0, v2, v3), side 2: texel (1, 0) at s = 3/4 along v0 -> v2.
  const glm::vec3 p = g.position[g.index(1, 1, 0)];
  EXPECT_NEAR(p.y, 0.75f, 1e-6f);
  EXPECT_NEAR(p.z, 0.25f, 1e-6f);
  EXPECT_TRUE(g.flags[g.index(1, 1, 0)] & kTexelUsed);
  EXPECT_FALSE(g.flags[g.index(1, 1, 1)] & kTexelUsed);  // x + y > m - 1
  // Face 0, side 4: texel (3, 0) at s = 7/8.
  EXPECT_NEAR(g.position[g.index(0, 3, 0)].x, 0.875f, 1e-6f);
}
