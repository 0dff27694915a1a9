// A texel-session container in the window (runtime/texel_patch_frame.h):
// there is no mesh and no camera, so the frame is the patch at the point the
// axis sliders, the light drag (light axes) and the orbit drag (view axes)
// set, composed on the CPU around the Viewer's GPU residual decode, as
// wtex-view --headless draws it.
#pragma once

#include <vector>

#include "common/decode/axis_positions.h"
#include "common/image/image.h"
#include "runtime/viewer.h"

namespace wtex::runtime::window {

struct TexelWindowFrame {
  ImageF image;                        // linear RGB, square
  FrameTimings timings;                // the decode's GPU figures
  std::vector<double> axis_positions;  // the point shown, one value per sampling axis
};

// The patch at `at` (axes not named at their first value) as a square of
// the window's smaller side; the presenter centres it.
Result<TexelWindowFrame> texel_window_frame(Viewer& viewer, const decode::AxisPositions& at, uint32_t width,
                                            uint32_t height);

// The window size (screen units) when none is given: the patch has no
// capture size to follow. Twice as wide as high, the square patch in the
// middle half leaves the overlay panel's quarter on the left free.
constexpr int kTexelWindowWidth = 1024, kTexelWindowHeight = 512;

}  // namespace wtex::runtime::window
