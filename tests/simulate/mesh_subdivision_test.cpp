// Midpoint subdivision (simulate/mesh_subdivision.h) and the scene option
// that applies it to a glTF mesh.
#include <array>
#include <cstring>
#include <map>
#include <utility>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "simulate/mesh_subdivision.h"
#include "simulate/primitives.h"
#include "tests/simulate/sim_test_util.h"

namespace wtex::sim {
namespace {

// A position's bits: equal only for vertices computed identically.
std::array<uint32_t, 3> bits(const glm::vec3& p) {
  std::array<uint32_t, 3> b;
  std::memcpy(b.data(), &p, sizeof b);
  return b;
}

// How many triangles use each undirected edge, keyed by the two end
// positions (a texture seam duplicates vertices, not positions).
std::map<std::pair<std::array<uint32_t, 3>, std::array<uint32_t, 3>>, int> edge_uses(const Mesh& m) {
  std::map<std::pair<std::array<uint32_t, 3>, std::array<uint32_t, 3>>, int> uses;
  for (size_t t = 0; t < m.triangle_count(); ++t)
    for (int e = 0; e < 3; ++e) {
      auto a = bits(m.positions[m.indices[3 * t + e]]), b = bits(m.positions[m.indices[3 * t + (e + 1) % 3]]);
      if (b < a) std::swap(a, b);
      ++uses[{a, b}];
    }
  return uses;
}

// A closed octahedron with a texture seam: vertex 6 repeats +x with another
// texture coordinate, used by the four faces on the −z side.
Mesh seamed_octahedron() {
  Mesh m;
  m.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {1, 0, 0}};
  m.normals = m.positions;
  m.texcoords = {{0, 0.5f}, {0.5f, 0.5f}, {0.25f, 0}, {0.25f, 1}, {0.25f, 0.5f}, {0.75f, 0.5f}, {1, 0.5f}};
  m.indices = {0, 2, 4, 4, 2, 1, 1, 3, 4, 4, 3, 0, 6, 5, 2, 2, 5, 1, 1, 5, 3, 3, 5, 6};
  return m;
}

TEST(MeshSubdivision, QuadruplesFacesInterpolatesAttributesAndStaysClosed) {
  const Mesh base = seamed_octahedron();
  ASSERT_TRUE(validate_mesh(base, "octahedron").ok());
  const Mesh once = subdivide_midpoint(base);
  ASSERT_TRUE(validate_mesh(once, "subdivided").ok());
  ASSERT_EQ(once.triangle_count(), 4 * base.triangle_count());
  EXPECT_EQ(subdivide_midpoint(base, 2).triangle_count(), 16 * base.triangle_count());
  // One new vertex per distinct (index) edge.
  std::map<std::pair<uint32_t, uint32_t>, int> index_edges;
  for (size_t t = 0; t < base.triangle_count(); ++t)
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = base.indices[3 * t + e], b = base.indices[3 * t + (e + 1) % 3];
      ++index_edges[{std::min(a, b), std::max(a, b)}];
    }
  EXPECT_EQ(once.vertex_count(), base.vertex_count() + index_edges.size());
  // The first child of each triangle is (a, mid(a,b), mid(c,a)).
  for (size_t t = 0; t < base.triangle_count(); ++t) {
    const uint32_t a = base.indices[3 * t], b = base.indices[3 * t + 1];
    const uint32_t ab = once.indices[12 * t + 1];
    EXPECT_EQ(once.indices[12 * t], a);
    EXPECT_EQ(once.positions[ab], 0.5f * (base.positions[a] + base.positions[b]));
    EXPECT_EQ(once.texcoords[ab], 0.5f * (base.texcoords[a] + base.texcoords[b]));
    EXPECT_NEAR(glm::dot(once.normals[ab], glm::normalize(base.normals[a] + base.normals[b])), 1.0f, 1e-6f);
  }
  // Closed before, closed after: every edge has exactly two triangles.
  for (const Mesh* m : {&base, &once})
    for (const auto& [edge, n] : edge_uses(*m)) ASSERT_EQ(n, 2);
}

TEST(MeshSubdivision, SceneOptionSubdividesTheGltfAndCapsTheFaceCount) {
  MeshSpec spec;
  spec.gltf = std::filesystem::path(test::scenes_dir()) / "../meshes/Duck.gltf";
  spec.subdivide = 1;
  auto once = build_scene_mesh(spec, false);
  ASSERT_TRUE(once.ok()) << once.error().message();
  EXPECT_EQ(once.value().triangle_count(), 4u * 4212u);
  spec.subdivide = 8;  // 4,212 · 4^8 = 276 M triangles
  auto too_many = build_scene_mesh(spec, false);
  ASSERT_FALSE(too_many.ok());
  EXPECT_NE(too_many.error().message().find("mesh.subdivide 8"), std::string::npos) << too_many.error().message();
}

}  // namespace
}  // namespace wtex::sim
