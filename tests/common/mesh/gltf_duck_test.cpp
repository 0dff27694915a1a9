// The bundled Duck (assets/meshes/Duck.gltf): facts from its provenance
// record, and a write_gltf -> load_gltf round trip.
#include <gtest/gtest.h>

#include <cmath>

#include "common/mesh/gltf_io.h"
#include "tests/common/image/scratch_dir.h"

namespace fs = std::filesystem;

namespace {

const fs::path kDuck = fs::path(WTEX_SOURCE_DIR) / "assets/meshes/Duck.gltf";

TEST(GltfDuck, CountsBoundsAndAttributes) {
  auto mesh = wtex::load_gltf(kDuck);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  EXPECT_EQ(mesh->triangle_count(), 4212u);
  EXPECT_EQ(mesh->vertex_count(), 2399u);
  ASSERT_EQ(mesh->normals.size(), 2399u);
  ASSERT_EQ(mesh->texcoords.size(), 2399u);
  // The root node's 0.01 scale is applied.
  const wtex::Bounds b = wtex::compute_bounds(*mesh);
  EXPECT_NEAR(b.min.x, -0.692985f, 1e-5f);
  EXPECT_NEAR(b.min.y, 0.099294f, 1e-5f);
  EXPECT_NEAR(b.min.z, -0.613282f, 1e-5f);
  EXPECT_NEAR(b.max.x, 0.961799f, 1e-5f);
  EXPECT_NEAR(b.max.y, 1.63970f, 1e-5f);
  EXPECT_NEAR(b.max.z, 0.539252f, 1e-5f);
  for (const glm::vec3& n : mesh->normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

TEST(GltfDuck, BaseColourTextureIsDecodedFromSrgb) {
  auto mesh = wtex::load_gltf(kDuck);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  ASSERT_TRUE(mesh->base_color.has_value());
  const wtex::ImageF& tex = *mesh->base_color;
  EXPECT_EQ(tex.width, 512);
  EXPECT_EQ(tex.height, 512);
  EXPECT_GE(tex.channels, 3);
  double mean_r = 0, mean_b = 0;
  for (size_t p = 0; p < tex.pixel_count(); ++p) {
    const float r = tex.data[p * static_cast<size_t>(tex.channels)];
    ASSERT_GE(r, 0.0f);
    ASSERT_LE(r, 1.0f);
    mean_r += r;
    mean_b += tex.data[p * static_cast<size_t>(tex.channels) + 2];
  }
  // A yellow duck: far more red than blue.
  EXPECT_GT(mean_r, 2.0 * mean_b);
  // Options can skip the texture entirely.
  wtex::GltfLoadOptions opts;
  opts.load_base_color = false;
  auto bare = wtex::load_gltf(kDuck, opts);
  ASSERT_TRUE(bare.ok());
  EXPECT_FALSE(bare->base_color.has_value());
}

TEST(GltfDuck, WriteThenLoadReproducesTheMesh) {
  auto mesh = wtex::load_gltf(kDuck);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  const fs::path dir = wtex_test::scratch_dir();
  ASSERT_TRUE(wtex::write_gltf(*mesh, dir / "copy.gltf").ok());
  EXPECT_EQ(wtex_test::entry_count(dir), 1u);  // self-contained, no temporaries
  auto back = wtex::load_gltf(dir / "copy.gltf");
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back->positions, mesh->positions);  // identity node: bit-exact
  EXPECT_EQ(back->indices, mesh->indices);
  EXPECT_EQ(back->texcoords, mesh->texcoords);
  ASSERT_EQ(back->normals.size(), mesh->normals.size());
  for (size_t i = 0; i < mesh->normals.size(); ++i)
    ASSERT_LT(glm::length(back->normals[i] - mesh->normals[i]), 1e-6f) << i;
  ASSERT_TRUE(back->base_color.has_value());
  // 8-bit sRGB in, 8-bit sRGB out: the same codes, so the same floats.
  EXPECT_EQ(back->base_color->data, mesh->base_color->data);
  EXPECT_EQ(back->base_color_factor, mesh->base_color_factor);
}

}  // namespace
