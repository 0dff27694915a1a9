// Where finished frames go. The frame loop (runtime/frame_loop.h) hands
// each frame to a Presenter and never knows whether it lands in a file
// (HeadlessPresenter) or a window (window::WindowPresenter): the two are
// presenters of the same frames.
#pragma once

#include <cstdint>

#include "common/core/result.h"
#include "common/image/image.h"

namespace wtex::runtime {

class Viewer;

// One finished frame: the viewer's last render (its colour target stays on
// the GPU for a presenter that copies it there, and is read back by one
// that needs it on the CPU), or an image made on the CPU (the window's
// error heat map).
struct Frame {
  uint32_t index = 0;              // frames counted from 0
  const Viewer* viewer = nullptr;  // the render to show; null: `image`
  const ImageF* image = nullptr;   // linear RGB
};

class Presenter {
 public:
  virtual ~Presenter() = default;
  // Before each frame: false while there is nothing to present on (a
  // minimized window); the loop then skips the frame.
  virtual Result<bool> begin_frame() = 0;
  // Shows or stores the frame; false when it was dropped (a window's
  // swapchain went out of date: it is recreated, the next frame shows).
  virtual Result<bool> present(const Frame& frame) = 0;
};

}  // namespace wtex::runtime
