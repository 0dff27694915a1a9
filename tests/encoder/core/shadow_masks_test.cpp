// The per-pixel lit maps (encoder/core/shadow_masks.h): a pixel is lit only when
// the shadow rays from both start offsets reach the light, so a surface with
// an occluder hovering just above it (interpenetrating geometry, where a
// renderer's own ray offset decides) is left out of the fits.
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "encoder/core/shadow_masks.h"
#include "encoder/core/texel_geometry.h"

namespace wtex::encoder {
namespace {

// A unit square's lower triangle in the z = 0 plane facing +z, one view from
// (0, 0, 3) with the light at the camera, and a depth map that sees the
// plane at every pixel.
struct PlaneScene {
  TexelGeometry geometry;
  CaptureGrid grid;
  SamplerSetup setup;
  std::vector<DepthMap> depth;

  PlaneScene() {
    Mesh mesh;
    mesh.positions = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {-0.5f, 0.5f, 0}};
    mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    mesh.indices = {0, 1, 2};
    geometry = compute_texel_geometry(mesh, make_atlas_layout(1, 8).value());
    GridPoint gp;
    gp.view = 0;
    gp.lights = {0};
    grid.axis_sizes = {1};
    grid.periodic = {false};
    grid.points = {gp};
    setup.grid = &grid;
    setup.geometry = &geometry;
    setup.intrinsics = {100, 100, 16, 16, 32, 32};
    glm::dmat4 pose(1.0);  // object → camera (y down, z forward) for a camera at z = 3
    pose[1][1] = -1.0;
    pose[2][2] = -1.0;
    pose[3][2] = 3.0;
    setup.view_poses = {pose};
    setup.view_centres = {glm::vec3(0, 0, 3)};
    setup.lights = {{LightSample{glm::vec3(0, 0, 3), glm::vec3(1.0f), false}}};
    setup.ray_offset = 1e-5f;
    DepthMap d;
    d.width = d.height = 32;
    d.z.assign(32 * 32, 3.0f);
    d.face.assign(32 * 32, 0u);
    depth = {d};
  }

  size_t lit_pixels() const {
    const ShadowMasks lit = render_shadow_masks(setup, grid, depth, 1);
    size_t n = 0;
    for (uint8_t v : lit.lit[0]) n += v;
    return n;
  }
};

TEST(ShadowMasks, AnOpenSkyLightsEveryPixel) {
  PlaneScene s;
  s.setup.occluded = [](const glm::vec3&, const glm::vec3&, float) { return false; };
  EXPECT_EQ(s.lit_pixels(), 32u * 32u);
}

TEST(ShadowMasks, AnOccluderOnlyTheHigherRayMeetsStillShadows) {
  // Something hovers 1e-4 above the plane: a ray started 1e-5 above the
  // surface passes under it, one started 100 × 1e-5 above starts beyond it.
  // Neither start is the "true" one, so the pixel must not count as lit.
  PlaneScene s;
  s.setup.occluded = [](const glm::vec3& origin, const glm::vec3&, float) { return origin.z > 1e-4f; };
  EXPECT_EQ(s.lit_pixels(), 0u);
}

TEST(ShadowMasks, AnOccluderOnlyTheLowerRayMeetsShadows) {
  PlaneScene s;
  s.setup.occluded = [](const glm::vec3& origin, const glm::vec3&, float) { return origin.z < 1e-4f; };
  EXPECT_EQ(s.lit_pixels(), 0u);
}

TEST(ShadowMasks, ALightBehindThePixelsTriangleShadows) {
  PlaneScene s;
  s.setup.occluded = [](const glm::vec3&, const glm::vec3&, float) { return false; };
  s.setup.lights = {{LightSample{glm::vec3(0, 0, -3), glm::vec3(1.0f), false}}};
  EXPECT_EQ(s.lit_pixels(), 0u);
}

}  // namespace
}  // namespace wtex::encoder
