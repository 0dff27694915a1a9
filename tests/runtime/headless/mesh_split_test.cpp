// A mesh whose draw arrays exceed one storage binding is drawn in chunks
// of consecutive faces, each with its own vertices and descriptor set
// (runtime/mesh_chunks.h): forced on the test sphere with a small binding,
// the frames equal the unsplit draw's bit for bit.
#include <gtest/gtest.h>

#include "runtime/mesh_chunks.h"
#include "runtime_test_util.h"

namespace {
using namespace wtex::runtime;

TEST(MeshSplit, ChunksKeepEveryFaceAndOnlyTheirVertices) {
  // Two quads of two triangles sharing vertices 1 and 2, cut after 3 faces.
  MeshArrays m;
  for (int v = 0; v < 6; ++v) m.positions.insert(m.positions.end(), {float(v), 0, 0});
  m.normals = m.positions;
  m.indices = {0, 1, 2, 1, 3, 2, 2, 3, 4, 3, 5, 4};
  for (int f = 0; f < 4; ++f) {
    for (int k = 0; k < 6; ++k) m.corner_uvs.push_back(float(10 * f + k));
    m.origins.insert(m.origins.end(), {uint32_t(f), uint32_t(100 + f)});
  }
  const auto chunks = split_mesh(m, 3 * 36);  // 3 faces a chunk
  ASSERT_EQ(chunks.size(), 2u);
  EXPECT_EQ(chunks[0].face_count, 3u);
  EXPECT_EQ(chunks[1].first_face, 3u);
  EXPECT_EQ(chunks[1].face_count, 1u);
  for (const MeshChunk& c : chunks)
    for (uint32_t f = 0; f < c.face_count; ++f) {
      for (int k = 0; k < 3; ++k) {
        const uint32_t local = c.arrays.indices[3 * f + k], global = m.indices[3 * (c.first_face + f) + k];
        ASSERT_LT(local, c.arrays.positions.size() / 3);
        EXPECT_EQ(c.arrays.positions[3 * local], m.positions[3 * global]) << "face " << c.first_face + f;
      }
      EXPECT_EQ(c.arrays.corner_uvs[6 * f], m.corner_uvs[6 * (c.first_face + f)]);
      EXPECT_EQ(c.arrays.origins[2 * f + 1], m.origins[2 * (c.first_face + f) + 1]);
    }
  EXPECT_EQ(chunks[0].arrays.positions.size(), 5u * 3) << "vertices 0..4";
  EXPECT_EQ(chunks[1].arrays.positions.size(), 3u * 3) << "only face 3's vertices 3, 5, 4";
  EXPECT_TRUE(mesh_fits_one_binding(m, 1024));
  EXPECT_FALSE(mesh_fits_one_binding(m, 64));
}

TEST(MeshSplit, ChunkedDrawEqualsTheWholeMeshDraw) {
  auto ctx = runtime_test::test_context();
  std::unique_ptr<Viewer> viewers[2];  // whole mesh, chunks
  for (int k = 0; k < 2; ++k) {
    ViewerOptions o = runtime_test::test_options();
    o.frame_format = FrameFormat::Float;
    ViewerBenchOptions b;
    if (k == 1) b.mesh_binding_bytes = 4096;  // 113 faces a chunk: 4 chunks of the sphere's 400
    auto v = Viewer::open(*ctx, runtime_test::sphere_container(), o, b);
    ASSERT_TRUE(v.ok()) << v.error().message();
    viewers[k] = std::move(v.value());
  }
  EXPECT_EQ(viewers[0]->mesh_parts(), 1u);
  EXPECT_EQ(viewers[1]->mesh_parts(), 4u);
  for (const ViewRequest& req : {ViewRequest{5u, {}, {}, {}, 0, 0}, ViewRequest{std::nullopt, 47.0, 10.0, 3.0, 200, 150}}) {
    wtex::ImageF frames[2];
    runtime_test::render_each(viewers, req, frames);
    ASSERT_FALSE(HasFatalFailure());
    size_t covered = 0;
    for (size_t i = 0; i < frames[0].pixel_count(); ++i) covered += frames[0].data[4 * i + 3] > 0.5f;
    EXPECT_GT(covered, 3000u);
    ASSERT_EQ(frames[0].data, frames[1].data);
  }
  for (auto& v : viewers) EXPECT_EQ(v->context().validation_faults(), 0u);
}

}  // namespace
