// What one frame shows, Vulkan-free: camera (pose + intrinsics), the lights
// in object space, and the blend of sampling-grid points whose residual the
// frame uses. Shared by the GPU renderer and the CPU reference.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "common/container/container_reader.h"
#include "common/core/result.h"
#include "common/decode/axis_positions.h"
#include "common/decode/view_interpolation.h"

namespace wtex::runtime {

struct ViewRequest {
  std::optional<uint32_t> view_index;  // exactly the camera of captured view N
  // Orbit camera around the mesh centre (degrees, object +y up); unset
  // fields take the values of captured view 0.
  std::optional<double> azimuth_deg, elevation_deg, distance;
  uint32_t width = 0, height = 0;  // 0 = the captured size
  // Indices into metadata extra.lights to switch on instead of the lights of
  // the grid point (--light). The residual still comes from the grid point.
  std::optional<std::vector<uint32_t>> lights;
  // The orbit looks at the mesh centre plus this offset (the window's pan);
  // zero for the CLI. Ignored with view_index. Last, so that positional
  // initialisers of the fields above stay valid.
  std::array<double, 3> target_offset{};
  // Positions on named sampling axes (--at, in each axis's units: degrees
  // for angles), applied after the camera placed the view axes and after
  // the light shortcuts: any axis can be set, a view axis too. With them
  // the lights are those of the grid points the point blends
  // (runtime/axis_point.h), so the model and the residual move together.
  decode::AxisPositions at;
  // --light-azimuth / --light-zenith: the light axis whose name holds the word.
  std::optional<double> light_azimuth_deg, light_zenith_deg;
};

struct FrameLight {
  std::array<double, 3> position{};   // object space
  std::array<double, 3> intensity{};
};

struct ViewSetup {
  std::array<double, 16> pose{};  // row-major object→camera, OpenCV axes (x right, y down, z forward)
  double fx = 0, fy = 0, cx = 0, cy = 0;
  uint32_t width = 0, height = 0;
  std::array<double, 3> camera_position{};  // object space
  std::vector<FrameLight> lights;
  std::vector<decode::GridWeight> weights;   // residual blend over the sampling grid
  std::vector<double> axis_positions;        // the point on each sampling axis the weights blend
  double near_plane = 0, far_plane = 0;      // from the mesh bounds
};

Result<ViewSetup> setup_view(const container::ContainerView& c, const ViewRequest& request);

// Object point -> camera coordinates under `pose`.
std::array<double, 3> to_camera(const std::array<double, 16>& pose, const std::array<double, 3>& p);

}  // namespace wtex::runtime
