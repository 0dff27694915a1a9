// wtex-export's pieces on the small sample container of the container tests:
// the PBR mapping, the per-corner atlas mesh, and GLB framing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

#include "common/container/container_reader.h"
#include "export/export_model.h"
#include "export/gltf_document.h"
#include "export/pbr_mapping.h"
#include "tests/common/container/sample_container.h"

namespace {

using namespace wtex::exporter;

wtex::container::ContainerView sample_view(std::vector<uint8_t>& bytes) {
  bytes = wtex_test::build_bytes(wtex_test::make_sample_contents());
  auto v = wtex::container::parse_container(bytes, "sample.wtex");
  EXPECT_TRUE(v.ok()) << (v.ok() ? "" : v.error().message());
  return v.value();
}

TEST(PbrMapping, GaussianLobeToGgx) {
  wtex::decode::Lobe lobe;
  lobe.model = wtex::container::SpecularModel::SimplifiedTorranceSparrow;
  lobe.ks = {0.5f, 0.25f, 0.0f};
  lobe.sigma = 0.1f;
  const PbrSpecular p = map_specular(lobe);
  ASSERT_TRUE(p.present);
  // alpha = 2 sigma = 0.2 = roughness^2; F0 = 4 alpha^2 K_s.
  EXPECT_NEAR(p.roughness, std::sqrt(0.2f), 1e-6f);
  EXPECT_NEAR(p.specular_color[0], 4 * 0.04f * 0.5f / kGltfDielectricF0, 1e-5f);
  EXPECT_NEAR(p.specular_color[1], 4 * 0.04f * 0.25f / kGltfDielectricF0, 1e-5f);
  EXPECT_EQ(p.specular_color[2], 0.0f);
  EXPECT_FALSE(p.clamped);
}

TEST(PbrMapping, RoughLobeClampsRoughnessAndReflectance) {
  wtex::decode::Lobe lobe;
  lobe.model = wtex::container::SpecularModel::SimplifiedTorranceSparrow;
  lobe.ks = {30.0f, 30.0f, 30.0f};
  lobe.sigma = 0.9f;  // alpha 1.8: beyond glTF's roughness 1
  const PbrSpecular p = map_specular(lobe);
  EXPECT_EQ(p.roughness, 1.0f);
  EXPECT_TRUE(p.clamped);
  EXPECT_NEAR(p.specular_color[0], 1.0f / kGltfDielectricF0, 1e-4f);
}

TEST(PbrMapping, NoLobeTurnsSpecularOff) {
  const PbrSpecular p = map_specular(wtex::decode::Lobe{});
  EXPECT_FALSE(p.present);
  EXPECT_EQ(p.specular_factor, 0.0f);
}

TEST(AtlasMesh, CornersLandOnTheirPatchesCornerTexels) {
  std::vector<uint8_t> bytes;
  const auto c = sample_view(bytes);
  auto m = atlas_mesh(c, "sample.wtex");
  ASSERT_TRUE(m.ok()) << m.error().message();
  ASSERT_EQ(m->positions.size(), 3u * c.mesh.face_count());
  const float W = float(c.atlas.width), H = float(c.atlas.height), far = float(c.atlas.patch_size) - 0.5f;
  for (uint32_t f = 0; f < c.mesh.face_count(); ++f) {
    const auto o = c.atlas.origins[f];
    const float ex[3] = {0.5f, far, 0.5f}, ey[3] = {0.5f, 0.5f, far};
    for (int k = 0; k < 3; ++k) {
      const glm::vec2 uv = m->uvs[3 * f + k];
      EXPECT_NEAR(uv.x * W, o.x + ex[k], 1e-4f) << "face " << f << " corner " << k;
      EXPECT_NEAR(uv.y * H, o.y + ey[k], 1e-4f) << "face " << f << " corner " << k;
      const uint32_t v = c.mesh.indices[3 * f + k];
      EXPECT_EQ(m->positions[3 * f + k].x, c.mesh.positions[3 * v]);
      EXPECT_NEAR(glm::length(m->normals[3 * f + k]), 1.0f, 1e-5f);
    }
  }
}

TEST(GltfDocument, BufferViewsAreAlignedAndInsideTheBuffer) {
  std::vector<uint8_t> bytes;
  const auto c = sample_view(bytes);
  auto model = build_export_model(c, {}, "sample.wtex");
  ASSERT_TRUE(model.ok()) << model.error().message();
  auto d = make_gltf_document(model.value(), "test", "sample.wtex");
  ASSERT_TRUE(d.ok()) << d.error().message();
  EXPECT_EQ(d->buffer.size() % 4, 0u);
  EXPECT_EQ(d->json["buffers"][0]["byteLength"].get<size_t>(), d->buffer.size());
  for (const auto& v : d->json["bufferViews"]) {
    EXPECT_EQ(v["byteOffset"].get<size_t>() % 4, 0u);
    EXPECT_LE(v["byteOffset"].get<size_t>() + v["byteLength"].get<size_t>(), d->buffer.size());
  }
  // The embedded image is a PNG.
  const auto& iv = d->json["bufferViews"][d->json["images"][0]["bufferView"].get<size_t>()];
  EXPECT_EQ(std::memcmp(d->buffer.data() + iv["byteOffset"].get<size_t>(), "\x89PNG", 4), 0);
}

}  // namespace
