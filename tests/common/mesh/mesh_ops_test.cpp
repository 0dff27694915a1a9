#include <gtest/gtest.h>

#include <limits>

#include "common/mesh/mesh.h"
#include "common/mesh/vec_math.h"

namespace {

TEST(MeshOps, AreaWeightedNormalsFavourTheLargerFace) {
  // Vertex 0 is shared by a big triangle in the xy plane (normal +z) and a
  // small one in the xz plane (normal -y); area weighting tilts toward +z.
  const std::vector<glm::vec3> p = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 0, 1}, {1, 0, 0}};
  const std::vector<uint32_t> idx = {0, 1, 2, 0, 3, 4};
  size_t degenerate = 99;
  const auto n = wtex::compute_area_weighted_normals(p, idx, &degenerate);
  EXPECT_EQ(degenerate, 0u);
  // Big face: cross((4,0,0),(0,4,0)) = (0,0,16); small: cross((0,0,1),(1,0,0)) = (0,1,0).
  const glm::vec3 want = glm::normalize(glm::vec3(0, 1, 16));
  EXPECT_LT(glm::length(n[0] - want), 1e-6f);
  EXPECT_LT(glm::length(n[1] - glm::vec3(0, 0, 1)), 1e-6f);
}

TEST(MeshOps, ZeroAreaFacesGiveAUnitFallbackAndAreCounted) {
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  size_t degenerate = 0;
  const auto n = wtex::compute_area_weighted_normals(p, {0, 1, 2}, &degenerate);
  EXPECT_EQ(degenerate, 3u);
  for (const auto& v : n) EXPECT_FLOAT_EQ(glm::length(v), 1.0f);
}

TEST(MeshOps, ValidateMeshCatchesEachDefect) {
  wtex::Mesh m;
  EXPECT_FALSE(wtex::validate_mesh(m, "empty").ok());
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  m.indices = {0, 1, 2};
  EXPECT_TRUE(wtex::validate_mesh(m, "good").ok());
  auto bad = m;
  bad.indices[1] = 3;
  auto st = wtex::validate_mesh(bad, "thing.gltf");
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message().find("thing.gltf"), std::string::npos);
  bad = m;
  bad.positions[0].x = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(wtex::validate_mesh(bad, "nan").ok());
  bad = m;
  bad.texcoords = {{0, 0}};
  EXPECT_FALSE(wtex::validate_mesh(bad, "uv count").ok());
  bad = m;
  bad.base_color = wtex::ImageF(2, 2, 3, 0.5f);  // texture without texcoords
  EXPECT_FALSE(wtex::validate_mesh(bad, "tex").ok());
}

TEST(VecMath, GuardsReturnFallbacksInsteadOfNaN) {
  EXPECT_EQ(wtex::safe_normalize(glm::vec3(0.0f)), glm::vec3(0, 0, 1));
  EXPECT_EQ(wtex::safe_normalize(glm::vec3(std::numeric_limits<float>::quiet_NaN(), 0, 0),
                                 glm::vec3(1, 0, 0)),
            glm::vec3(1, 0, 0));
  EXPECT_FLOAT_EQ(glm::length(wtex::safe_normalize(glm::vec3(3, 4, 0))), 1.0f);
  EXPECT_FLOAT_EQ(wtex::safe_acos(1.0000001f), 0.0f);
  EXPECT_FLOAT_EQ(wtex::safe_sqrt(-1e-9f), 0.0f);
}

}  // namespace
