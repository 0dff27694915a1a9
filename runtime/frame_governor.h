// The frame-time governor (--frame-budget-ms): while the camera, the light
// or the budget moves, each frame renders at a resolution scale chosen from
// the GPU timestamps of the frames before it so that its frame time stays
// within the budget, and is upscaled to the output; once input stops the
// next frame is at full resolution. Vulkan-free, so tests can drive it.
//
// The model: a frame costs decode + draw, where the decode does not depend
// on the resolution and the draw is a fixed part (vertices, primitives,
// clears: on lavapipe a quarter-scale fish frame still draws in about a
// third of the full one's time) plus a part that grows with the pixels:
// draw(s) = fixed + per_area · s². Two recent frames at different scales
// give both parts; with one scale measured so far the fixed part is taken
// as 0. The decode is predicted by the largest of the last few decodes of
// its kind: a new grid sample or blend (the caller knows whether the next
// frame needs one: Viewer::would_decode_new_sample), or the small top-ups
// of blocks that turned to face the camera.
#pragma once

#include <deque>

namespace wtex::runtime {

class FrameGovernor {
 public:
  // budget_ms <= 0 turns the governor off: every frame at scale 1.
  explicit FrameGovernor(double budget_ms, double min_scale = 0.25);

  bool enabled() const { return budget_ms_ > 0; }
  // The scale of the next frame, in [min_scale, 1]: 1 when input stopped
  // (`moving` false) or the governor is off. `new_sample`: the frame will
  // decode a new grid sample or blend.
  double next_scale(bool moving, bool new_sample = true) const;
  // What the last frame cost (GPU ms) at the scale it was rendered at, and
  // whether its decode was of a new sample or blend.
  void record(double scale, double decode_ms, double draw_ms, bool new_sample = true);

 private:
  double budget_ms_ = 0, min_scale_ = 0.25;
  struct Draw {
    double scale = 0, ms = 0;
  };
  Draw last_, other_;  // the last draw, and the last one at another scale (scale 0: none)
  std::deque<double> new_sample_ms_, top_up_ms_;  // recent decodes of each kind
};

}  // namespace wtex::runtime
