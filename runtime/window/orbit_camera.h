// The window's camera, Vulkan-free: an orbit (azimuth, elevation, distance
// about a target that panning moves), or exactly a captured view (number
// keys, arrow-key steps along the sampling axes) until the user moves it.
// Produces the ViewSetup the shared renderer draws (setup_view does the
// projection, lights and residual blend, as for --headless).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "runtime/view_setup.h"

namespace wtex::runtime::window {

struct OrbitCamera {
  double azimuth_deg = 0, elevation_deg = 0, distance = 1;
  std::array<double, 3> target_offset{};  // from the mesh centre
  std::optional<uint32_t> captured_view;  // exact camera of this captured view
  std::optional<uint32_t> grid_point;     // with the residual and lights of this grid point
  double light_yaw_deg = 0, light_pitch_deg = 0;  // the light drag, about the target (no light axes)
  // Sampling-axis settings (runtime/window/axis_controls.h), applied after
  // the camera; a jump to a captured view clears them.
  decode::AxisPositions at;
};

class CameraRig {
 public:
  // InvalidData when the container records no camera.
  static Result<CameraRig> make(const container::ContainerView& c);

  OrbitCamera initial() const;  // exactly captured view 0
  uint32_t view_count() const { return uint32_t(poses_.size()); }
  double radius() const { return radius_; }

  void orbit(OrbitCamera& cam, double d_azimuth_deg, double d_elevation_deg) const;
  // Pixels of a `width`-wide frame: the object follows the cursor.
  void pan(OrbitCamera& cam, double dx_px, double dy_px, uint32_t width) const;
  void dolly(OrbitCamera& cam, double factor) const;
  void move_light(OrbitCamera& cam, double d_yaw_deg, double d_pitch_deg) const;
  // F: target back on the mesh centre, distance so the bounding sphere fits.
  void frame(OrbitCamera& cam, uint32_t width, uint32_t height) const;
  // Double-click: orbit about the mesh centre again (distance kept).
  void recentre(OrbitCamera& cam) const;
  // Number keys: NotFound when no grid point was captured from view n.
  Status jump_to_view(OrbitCamera& cam, uint32_t n) const;
  // Arrow keys: the neighbouring grid point along `axis` (periodic axes
  // wrap, others clamp), shown from the view it was captured from.
  Status step_axis(OrbitCamera& cam, uint32_t axis, int delta) const;

  Result<ViewSetup> setup(const OrbitCamera& cam, uint32_t width, uint32_t height) const;
  // The captured view (one with a grid point) whose camera centre lies in
  // the direction closest to `camera_position`, seen from the mesh centre.
  uint32_t nearest_captured_view(const std::array<double, 3>& camera_position) const;

 private:
  const container::ContainerView* c_ = nullptr;
  std::array<double, 3> centre_{};
  double radius_ = 1;
  double fx_ = 1, fy_ = 1;
  uint32_t cam_width_ = 1, cam_height_ = 1;
  std::vector<std::array<double, 16>> poses_;
  std::vector<uint32_t> views_with_grid_;
  struct GridPoint {
    int64_t view = -1;
    std::vector<uint32_t> lights;
  };
  std::vector<GridPoint> grid_;
  Status place_at_view(OrbitCamera& cam, uint32_t view) const;
};

}  // namespace wtex::runtime::window
