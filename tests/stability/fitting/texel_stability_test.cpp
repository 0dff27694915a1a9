// Stability suite, the encoder's texel inputs (docs/stability.md): texel
// geometry of degenerate (zero-area) triangles and cancelling vertex
// normals, and the sampler on all-saturated and never-visible texels.
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "encoder/core/lambert_fit.h"
#include "encoder/core/texel_geometry.h"
#include "encoder/core/texel_sampler.h"

namespace wtex::encoder {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

TexelGeometry geometry_of(const std::vector<glm::vec3>& p, const std::vector<glm::vec3>& n, int m) {
  Mesh mesh;
  mesh.positions = p;
  mesh.normals = n;
  for (uint32_t i = 0; i < p.size(); ++i) mesh.indices.push_back(i);
  auto atlas = make_atlas_layout(p.size() / 3, m);
  EXPECT_TRUE(atlas.ok());
  return compute_texel_geometry(mesh, atlas.value());
}

size_t usable_count(const TexelGeometry& g) {
  size_t n = 0;
  for (size_t i = 0; i < g.flags.size(); ++i) n += g.usable(i);
  return n;
}

void expect_all_finite(const TexelGeometry& g) {
  for (size_t i = 0; i < g.position.size(); ++i) {
    ASSERT_TRUE(finite(g.position[i])) << i;
    ASSERT_TRUE(finite(g.normal[i])) << i;
    const float len = glm::length(g.normal[i]);
    ASSERT_TRUE(len == 0.0f || std::fabs(len - 1.0f) < 1e-6f) << "normal length " << len;
  }
}

const glm::vec3 kUp(0, 0, 1);

TEST(TexelStability, ZeroAreaTrianglesAreFlaggedAndStayFinite) {
  // A point triangle, an exactly collinear one, and collinear in decimal
  // with fp32 rounding (the cross product is rounding noise, not zero).
  const std::vector<std::vector<glm::vec3>> faces = {
      {{0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}},
      {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}},
      {{0.1f, 0.2f, 0.3f}, {0.3f, 0.6f, 0.9f}, {0.7f, 1.4f, 2.1f}},
      {{0.1f, 0.1f, 0.1f}, {0.1f, 0.1f, 0.1f}, {0.9f, 0.3f, 0.2f}},  // two corners coincide
  };
  for (size_t k = 0; k < faces.size(); ++k) {
    const TexelGeometry g = geometry_of(faces[k], {kUp, kUp, kUp}, 8);
    expect_all_finite(g);
    EXPECT_EQ(g.face_normal[0], glm::vec3(0.0f)) << "face " << k;
    EXPECT_EQ(usable_count(g), 0u) << "face " << k;
  }
}

TEST(TexelStability, TinyAndHugeButValidTrianglesKeepTheirNormal) {
  // Whether a triangle is degenerate depends on its shape, not its size:
  // edges of 1e-9 and of 1e18 object units both give the +z face normal.
  for (float scale : {1e-9f, 1e-3f, 1.0f, 1e6f, 1e18f}) {
    const TexelGeometry g =
        geometry_of({glm::vec3(0, 0, 0) * scale, glm::vec3(1, 0, 0) * scale, glm::vec3(0, 1, 0) * scale},
                    {kUp, kUp, kUp}, 8);
    expect_all_finite(g);
    EXPECT_NEAR(g.face_normal[0].z, 1.0f, 1e-6f) << "scale " << scale;
    EXPECT_EQ(usable_count(g), used_texels_per_patch(8)) << "scale " << scale;
  }
}

TEST(TexelStability, CancellingVertexNormalsFallBackToTheFaceNormal) {
  // Opposite vertex normals: their interpolation passes through zero
  // (exactly at s = 1/2 with m = 5) or through a rounding-sized vector whose
  // direction is noise. Either way the texel uses the face normal.
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const glm::vec3 tilt = glm::normalize(glm::vec3(0.0f, 1e-6f, -1.0f));
  for (const glm::vec3& n1 : {glm::vec3(0, 0, -1), tilt}) {
    const TexelGeometry g = geometry_of(p, {kUp, n1, kUp}, 5);
    expect_all_finite(g);
    EXPECT_EQ(usable_count(g), used_texels_per_patch(5));
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x + y <= 4; ++x) {
        const glm::vec2 st = texel_barycentric(x, y, 5);
        const glm::vec3 interp = (1 - st.x - st.y) * kUp + st.x * n1 + st.y * kUp;
        const glm::vec3 n = g.normal[g.index(0, x, y)];
        if (glm::length(interp) < 1e-4f) {
          EXPECT_EQ(n, kUp) << x << "," << y;  // the face normal
        } else {
          // Elsewhere the interpolated normal, to fp32 accuracy.
          EXPECT_NEAR(glm::dot(n, glm::normalize(interp)), 1.0f, 1e-5f) << x << "," << y;
        }
      }
  }
  // All three vertex normals zero (a broken input the reader would reject):
  // the face normal again, never NaN.
  const TexelGeometry g = geometry_of(p, {glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)}, 4);
  expect_all_finite(g);
  EXPECT_EQ(g.normal[g.index(0, 0, 0)], kUp);
}

// One triangle facing +z, one camera at (0, 0, 3) looking down −z, a point
// light at the camera, 2 polarizer images filled with `value`.
struct OneViewScene {
  TexelGeometry geometry;
  CaptureGrid grid;
  std::vector<ImageF> images;
  SamplerSetup setup;

  OneViewScene(float value, float camera_z) {
    geometry = geometry_of({{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {-0.5f, 0.5f, 0}}, {kUp, kUp, kUp}, 8);
    GridPoint gp;
    gp.view = 0;
    gp.lights = {0};
    gp.images = {0, 1};
    gp.polarizer_deg = {0, 90};
    gp.saturation = 1.0f;  // an 8-bit input at exposure 1
    grid.axis_sizes = {1};
    grid.periodic = {false};
    grid.points = {gp};
    grid.separators.push_back(PolarizerSeparator::make({0, 90}).value());
    images = {ImageF(64, 64, 3, value), ImageF(64, 64, 3, value)};
    setup.grid = &grid;
    setup.geometry = &geometry;
    setup.images = &images;
    setup.intrinsics = {100, 100, 32, 32, 64, 64};
    // Object → camera (OpenCV axes: y down, z forward) for a camera at
    // (0, 0, camera_z) looking at the origin.
    glm::dmat4 pose(1.0);
    const double s = camera_z > 0 ? -1.0 : 1.0;
    pose[1][1] = s;
    pose[2][2] = s;
    pose[3][2] = std::fabs(camera_z);
    setup.view_poses = {pose};
    setup.view_centres = {glm::vec3(0, 0, camera_z)};
    setup.lights = {{LightSample{glm::vec3(0, 0, camera_z), glm::vec3(1.0f), false}}};
  }
};

TEST(TexelStability, AllSaturatedTexelsAreRejectedAndCounted) {
  OneViewScene scene(1.0f, 3.0f);
  FaceSamples out;
  SamplerCounters counters;
  sample_face(scene.setup, 0, false, out, counters);
  EXPECT_EQ(counters.valid_samples.load(), 0u);
  EXPECT_EQ(counters.saturated_samples.load(), used_texels_per_patch(8));
  for (uint8_t f : out.flags) EXPECT_EQ(f, 0);
  // The same scene just below saturation is sampled and separated.
  OneViewScene below(0.99f, 3.0f);
  FaceSamples ok;
  SamplerCounters c2;
  sample_face(below.setup, 0, false, ok, c2);
  EXPECT_EQ(c2.valid_samples.load(), used_texels_per_patch(8));
  for (size_t i = 0; i < ok.flags.size(); ++i)
    if (ok.flags[i] & kSampleValid) {
      EXPECT_NEAR(ok.diffuse[i].r, 2 * 0.99f, 1e-5f);
      EXPECT_EQ(ok.specular[i].r, 0.0f);
    }
}

TEST(TexelStability, NeverVisibleTexelsGetNoSamplesAndAFiniteFill) {
  OneViewScene scene(0.5f, -3.0f);  // the camera looks at the back face
  FaceSamples out;
  SamplerCounters counters;
  sample_face(scene.setup, 0, false, out, counters);
  EXPECT_EQ(counters.valid_samples.load(), 0u);
  EXPECT_EQ(counters.saturated_samples.load(), 0u);
  // Nothing measured: the Lambert fill leaves finite zeros.
  std::vector<LambertTexel> texels(scene.geometry.atlas.patch_texels(0));
  std::vector<bool> usable(texels.size());
  for (size_t i = 0; i < texels.size(); ++i) usable[i] = scene.geometry.usable(i);
  fill_unmeasured_texels(texels, usable, 8);
  for (const LambertTexel& t : texels) EXPECT_EQ(t.kd, glm::vec3(0.0f));
}

}  // namespace
}  // namespace wtex::encoder
