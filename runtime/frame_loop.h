// The one frame loop of wtex-view: headless and the window run the same
// steps, only their FrameSource (what to show) and Presenter (where it
// goes) differ. Per frame: the source may stop the loop; the presenter gets
// ready (or is minimized: the source idles); the source plans the frame
// (the view to render, if any); the viewer renders; the source composes
// what to show (the window draws its overlay then); the presenter shows
// it. The source sees each step's result and decides what an error means
// (the window reports a failed screenshot and goes on; headless stops at
// any error).
#pragma once

#include <optional>

#include "runtime/presenter.h"
#include "runtime/viewer.h"

namespace wtex::runtime {

// What one frame renders.
struct FramePlan {
  Viewer* viewer = nullptr;       // renders `view`; null: nothing to render this frame
  std::optional<ViewSetup> view;  // nullopt: the viewer's last frame stays as it is
  double resolution_scale = 1.0;  // the frame-time governor's (runtime/frame_governor.h)
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Before the presenter gets ready (input, opened files): false stops the loop.
  virtual Result<bool> keep_going() = 0;
  // The presenter has nothing to show on: wait a little before trying again.
  virtual void idle() {}
  // What to render for this frame; nullopt stops the loop.
  virtual Result<std::optional<FramePlan>> plan_frame() = 0;
  // After Viewer::render (wall_ms: its wall-clock time): an error returned
  // here stops the loop.
  virtual Status rendered(const Result<FrameTimings>& timings, double wall_ms) = 0;
  // After the render: what the presenter shows (the viewer's frame or a
  // CPU image; Frame::index is the loop's).
  virtual Result<Frame> compose_frame() = 0;
  // After Presenter::present (wall_ms: its wall-clock time); an error
  // returned here stops the loop.
  virtual Status presented(const Result<bool>& shown, double wall_ms) = 0;
};

// Runs frames until the source stops or a step fails; the frames are
// numbered from 0 (Frame::index), counting those the presenter dropped.
Status run_frame_loop(FrameSource& source, Presenter& presenter);

}  // namespace wtex::runtime
