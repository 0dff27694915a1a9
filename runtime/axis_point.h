// Where on the container's sampling axes a frame lies beyond what the orbit
// camera sets (--at, --light-azimuth/--light-zenith), and which of the rig's
// lights are on there. Vulkan-free: the GPU renderer and the CPU reference
// both draw the ViewSetup this feeds.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/container/metadata_section.h"
#include "common/core/result.h"
#include "common/decode/axis_positions.h"
#include "common/decode/view_interpolation.h"

namespace wtex::runtime {

// The light direction shortcuts: each sets the light-role axis whose name
// contains "azimuth" (resp. "zenith"). InvalidArgument, listing the light
// axes, when the container has no such axis.
Status apply_light_direction(const std::vector<container::SamplingAxis>& axes, std::optional<double> azimuth_deg,
                             std::optional<double> zenith_deg, std::vector<double>& positions);

// One rig light (index into metadata extra.lights) and the share of its
// intensity that is on.
struct LightShare {
  uint32_t light = 0;
  double share = 0;
};

// The lights of a blend of grid points: each grid point's lights
// (extra.grid_points[g].lights) weighted by the grid point's weight and
// summed per light. The model is linear in the light intensities, so this is
// the Lambert + Torrance-Sparrow part blended exactly as the residual is;
// on a grid point it is that point's lights at full intensity. Lights whose
// share is below 1e-6 are dropped. InvalidData when a listed light is not
// an index.
Result<std::vector<LightShare>> lights_of_blend(const nlohmann::json& grid_points,
                                                const std::vector<decode::GridWeight>& weights);

}  // namespace wtex::runtime
