// Texel-session containers (metadata extra.session_kind "texel": one square
// patch at the origin with normal +z, no mesh to speak of, no camera;
// docs/session.md): a frame is the patch on a flat quad facing the camera,
// filling the image, at one point of the (light azimuth, light zenith, view
// azimuth, view zenith) grid, the model shaded at those angles: the paper's
// Fig. 14 images.
//
// The residual is the GPU decode at the point (Viewer::render, the same
// decode as image containers); the model is evaluated per texel on the CPU
// with common/decode/point_light_shading.h (every texel shares the point and
// the normal, so the draw would add nothing but a quad). The texel-space CPU
// reference is wtex-eval --at ... --at-images (decoded.exr).
#pragma once

#include <vector>

#include "common/container/container_reader.h"
#include "common/image/image.h"
#include "runtime/viewer.h"

namespace wtex::runtime {

// Whether the container was encoded from a texel session.
bool is_texel_container(const container::ContainerView& c);

// What a texel frame sees: the light and the camera directions (unit, from
// the patch at the origin; +z is the normal) and the grid blend.
struct TexelView {
  std::array<double, 3> light_direction{}, view_direction{};
  std::array<double, 3> light_intensity{1, 1, 1};
  std::vector<double> axis_positions;
  std::vector<decode::GridWeight> weights;
};

// The point: every axis at its first value, then `at` (names as the
// container's axes: light_azimuth, light_zenith, view_azimuth, view_zenith;
// an axis the container lacks is 0°). InvalidArgument for unknown names.
Result<TexelView> texel_view(const container::ContainerView& c, const decode::AxisPositions& at);

// Decodes the residual at the point on the GPU and composes the patch
// (mode as --mode), stretched to width × height (nearest texel: each
// texel a block of pixels). Linear RGB. `timings` (optional) gets the
// Viewer's GPU figures of the decode (zero when the mode needs no residual).
Result<ImageF> render_texel_patch(Viewer& viewer, const TexelView& view, uint32_t width, uint32_t height,
                                  FrameTimings* timings = nullptr);

}  // namespace wtex::runtime
