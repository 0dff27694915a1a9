// wtex-view --sweep NAME --frames N: the positions a sweep along one
// sampling axis visits. Vulkan-free.
#pragma once

#include <cstdint>
#include <string>

#include "common/container/metadata_section.h"
#include "common/core/result.h"

namespace wtex::runtime {

// Frame i of n on the axis named `name`: a periodic axis steps over one
// period (span + one mean step, as the interpolation wraps it) in n equal
// steps from its first value; an open axis runs from its first value to its
// last, both included (one frame: the first value). InvalidArgument,
// listing the axes, when no axis has that name.
Result<double> sweep_position(const std::vector<container::SamplingAxis>& axes, const std::string& name, uint32_t i,
                              uint32_t n);

}  // namespace wtex::runtime
