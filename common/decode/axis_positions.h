// Named positions on a container's sampling axes ("light_azimuth=45,
// turntable_deg=30"), shared by wtex-eval --at and wtex-view --at: the
// parsing and the mapping of names onto the container's axes.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "common/container/metadata_section.h"
#include "common/core/result.h"

namespace wtex::decode {

// One position per named axis, in the axis's units (degrees for angles).
using AxisPositions = std::vector<std::pair<std::string, double>>;

// "NAME=VALUE[,NAME=VALUE...]". InvalidArgument naming the bad part.
Result<AxisPositions> parse_axis_positions(const std::string& text);

// Writes each named position into `positions` (one per axis of `axes`).
// InvalidArgument when a name is not an axis of the container (the message
// lists the axes it has) or a value is not finite.
Status apply_axis_positions(const std::vector<container::SamplingAxis>& axes, const AxisPositions& at,
                            std::vector<double>& positions);

// The axis values of grid point `flat_index` (row-major, last axis fastest).
// OutOfBounds when it is not below the grid size.
Result<std::vector<double>> grid_point_positions(const std::vector<container::SamplingAxis>& axes,
                                                 uint64_t flat_index);

}  // namespace wtex::decode
