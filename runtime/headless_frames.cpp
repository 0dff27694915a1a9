#include "runtime/headless_frames.h"

#include <algorithm>

#include "runtime/axis_sweep.h"

namespace wtex::runtime {

HeadlessFrames::HeadlessFrames(Viewer& viewer, const ViewRequest& request, uint32_t frames, std::string name,
                               std::string sweep, double frame_budget_ms, uint32_t settle_frames)
    : viewer_(viewer),
      request_(request),
      frames_(frames),
      name_(std::move(name)),
      sweep_(std::move(sweep)),
      governor_(frame_budget_ms),
      settle_frames_(settle_frames) {}

std::string HeadlessFrames::frame_name() const {
  return "frame " + std::to_string(next_ + 1) + " of " + std::to_string(frames_ + settle_frames_);
}

Result<std::optional<FramePlan>> HeadlessFrames::plan_frame() {
  ViewRequest req = request_;
  // The settling frames stay at the last moving frame's view.
  const uint32_t i = std::min(next_, frames_ - 1);  // frames_ >= 1 (checked by the CLI)
  if (!sweep_.empty()) {
    auto p = sweep_position(viewer_.container().metadata.sampling_axes, sweep_, i, frames_);
    if (!p) return make_error(p.error().code(), name_ + ": " + p.error().detail());
    req.at.emplace_back(sweep_, p.value());  // last, so it wins over an --at of the same axis
  } else if (frames_ > 1) {
    // Orbit: N azimuth steps of 360/N from the first azimuth (default 0).
    req.azimuth_deg = request_.azimuth_deg.value_or(0.0) + 360.0 * i / frames_;  // frames_ > 1
  }
  auto view = setup_view(viewer_.container(), req);
  if (!view) return make_error(view.error().code(), name_ + ": " + view.error().detail());
  const bool moving = frames_ > 1 && next_ < frames_;
  const double scale = governor_.next_scale(moving, viewer_.would_decode_new_sample(view.value()));
  return std::optional<FramePlan>(FramePlan{&viewer_, std::move(view.value()), scale});
}

Status HeadlessFrames::rendered(const Result<FrameTimings>& t, double) {
  if (!t) return make_error(t.error().code(), name_ + ": rendering " + frame_name() + ": " + t.error().detail());
  // A decode of a new sample or blend: frames that only topped up blocks
  // turning to face the camera count in frame_ms, not here.
  if (t->new_samples > 0) {
    figures_.decode_ms.push_back(t->decode_ms);
    figures_.table_ms.push_back(t->table_ms);
  }
  governor_.record(t->resolution_scale, t->decode_ms, t->draw_ms, t->new_samples > 0);
  figures_.resolution_scale.push_back(t->resolution_scale);
  figures_.draw_ms.push_back(t->draw_ms);
  figures_.frame_ms.push_back(t->frame_ms);
  return ok_status();
}

Status HeadlessFrames::presented(const Result<bool>& shown, double) {
  if (!shown) return make_error(shown.error().code(), name_ + ": " + shown.error().detail());
  ++next_;
  return ok_status();
}

}  // namespace wtex::runtime
