// What wtex-view --headless shows: one view (a captured one, --view-index,
// or the orbit camera's) or an orbit of N frames at azimuth steps of 360/N,
// each rendered once and handed to the presenter (the frame loop,
// runtime/frame_loop.h). It keeps the GPU timings of every frame for
// --timings.
#pragma once

#include <string>
#include <vector>

#include "runtime/frame_governor.h"
#include "runtime/frame_loop.h"

namespace wtex::runtime {

// The figures of a headless run, one entry per frame (decode and table:
// per frame that decoded a new grid sample or blend).
struct HeadlessFigures {
  std::vector<double> decode_ms, draw_ms, frame_ms, table_ms;
  std::vector<double> resolution_scale;  // one per frame
};

class HeadlessFrames : public FrameSource {
 public:
  // `request`: the first frame's view; with frames > 1 the azimuth steps
  // by 360/frames from request.azimuth_deg (default 0), or, with `sweep`
  // naming a sampling axis, the camera stays and that axis moves
  // (runtime/axis_sweep.h). `name` (the container's) begins every error.
  // `frame_budget_ms` > 0 runs the frame-time governor: the moving frames
  // (an orbit or sweep of several frames) render at the scale it chooses;
  // `settle_frames` more frames then stay at the last view, not moving.
  HeadlessFrames(Viewer& viewer, const ViewRequest& request, uint32_t frames, std::string name,
                 std::string sweep = {}, double frame_budget_ms = 0, uint32_t settle_frames = 0);

  Result<bool> keep_going() override { return next_ < frames_ + settle_frames_; }
  Result<std::optional<FramePlan>> plan_frame() override;
  Status rendered(const Result<FrameTimings>& timings, double wall_ms) override;
  Result<Frame> compose_frame() override { return Frame{0, &viewer_, nullptr}; }
  Status presented(const Result<bool>& shown, double wall_ms) override;
  const HeadlessFigures& figures() const { return figures_; }

 private:
  // "frame 2 of 3": how far the run got (a GPU fault names only its call).
  std::string frame_name() const;
  Viewer& viewer_;
  ViewRequest request_;
  uint32_t frames_ = 1, next_ = 0;
  std::string name_;
  std::string sweep_;  // empty: an orbit
  FrameGovernor governor_;
  uint32_t settle_frames_ = 0;
  HeadlessFigures figures_;
};

}  // namespace wtex::runtime
