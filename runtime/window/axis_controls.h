// The window's controls of the sampling axes (Vulkan-free): the overlay's
// slider per axis, the light drag along the light axes and the script's
// `at NAME VALUE` all set named positions on the OrbitCamera, which
// setup_view applies after the camera (ViewRequest::at).
#pragma once

#include <string>
#include <vector>

#include "common/container/metadata_section.h"
#include "runtime/window/orbit_camera.h"

namespace wtex::runtime::window {

// The slider range of an axis: its first and last values, a periodic axis
// up to one period past the first.
struct AxisRange {
  double lo = 0, hi = 0;
};
AxisRange axis_range(const container::SamplingAxis& axis);

// Sets `axis` to `value` (a periodic axis wrapped into its range, an open one
// clamped to it), replacing an earlier setting of the same axis.
void set_axis(OrbitCamera& cam, const container::SamplingAxis& axis, double value);

// The light drag: the first light axis moves by d_first, the second (if
// any) by d_second, in degrees of drag (an axis in other units moves one
// step per 30° of drag), from `shown` (the positions of the frame on
// screen). False when the container has no light axis (the caller then
// rotates the rig's lights instead).
bool move_light_axes(OrbitCamera& cam, const std::vector<container::SamplingAxis>& axes,
                     const std::vector<double>& shown, double d_first, double d_second);

// The same along the first two axes of `role` (a texel container's orbit
// drag moves its view axes so). False when the container has none.
bool move_axes_of_role(OrbitCamera& cam, const std::vector<container::SamplingAxis>& axes, container::AxisRole role,
                       const std::vector<double>& shown, double d_first, double d_second);

// InvalidArgument, listing the axes, when the container has no axis `name`.
Status set_axis_by_name(OrbitCamera& cam, const std::vector<container::SamplingAxis>& axes, const std::string& name,
                        double value);

}  // namespace wtex::runtime::window
