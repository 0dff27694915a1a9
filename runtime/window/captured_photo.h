// The captured photograph a window frame at a captured view can be compared
// with (--session): as wtex-eval's image-space score sees the input, the
// diffuse plus specular light separated from the grid point's polarizer
// images (encoder::CaptureGrid's point and separator, I_d + I_s), linear RGB at the
// capture size. (wtex-eval also leaves saturated pixels out; this does not.)
#pragma once

#include <cstdint>

#include "common/image/image.h"
#include "common/session/session.h"

namespace wtex::runtime::window {

// `grid_point` < 0: the first grid point captured from `view` (the one
// --view-index shows). NotFound when no image of the session has it.
Result<ImageF> captured_photograph(const Session& session, uint32_t view, int64_t grid_point);

}  // namespace wtex::runtime::window
