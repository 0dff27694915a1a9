// What wtex-view --headless shows for a texel-session container: the patch
// at one point (--at, --light-azimuth/--light-zenith), or a sweep of N
// frames along one axis (--sweep NAME --frames N); runtime/texel_patch_frame.h.
#pragma once

#include <string>

#include "runtime/frame_loop.h"
#include "runtime/texel_patch_frame.h"

namespace wtex::runtime {

class TexelFrames : public FrameSource {
 public:
  // `at`: the point of every frame (the sweep's axis then moves). `name`
  // (the container's) begins every error.
  TexelFrames(Viewer& viewer, decode::AxisPositions at, uint32_t frames, std::string sweep, uint32_t width,
              uint32_t height, std::string name);

  Result<bool> keep_going() override { return next_ < frames_; }
  Result<std::optional<FramePlan>> plan_frame() override;
  Status rendered(const Result<FrameTimings>&, double) override { return ok_status(); }
  Result<Frame> compose_frame() override { return Frame{0, nullptr, &image_}; }
  Status presented(const Result<bool>& shown, double wall_ms) override;

 private:
  Viewer& viewer_;
  decode::AxisPositions at_;
  uint32_t frames_ = 1, next_ = 0, width_ = 0, height_ = 0;
  std::string sweep_, name_;
  ImageF image_;
};

}  // namespace wtex::runtime
