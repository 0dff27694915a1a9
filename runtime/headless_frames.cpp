#include "runtime/headless_frames.h"

namespace wtex::runtime {

HeadlessFrames::HeadlessFrames(Viewer& viewer, const ViewRequest& request, uint32_t frames, std::string name)
    : viewer_(viewer), request_(request), frames_(frames), name_(std::move(name)) {}

std::string HeadlessFrames::frame_name() const {
  return "frame " + std::to_string(next_ + 1) + " of " + std::to_string(frames_);
}

Result<std::optional<FramePlan>> HeadlessFrames::plan_frame() {
  ViewRequest req = request_;
  // Orbit: N azimuth steps of 360/N from the first azimuth (default 0).
  if (frames_ > 1) req.azimuth_deg = request_.azimuth_deg.value_or(0.0) + 360.0 * next_ / frames_;  // frames_ > 1
  auto view = setup_view(viewer_.container(), req);
  if (!view) return make_error(view.error().code(), name_ + ": " + view.error().detail());
  return std::optional<FramePlan>(FramePlan{&viewer_, std::move(view.value())});
}

Status HeadlessFrames::rendered(const Result<FrameTimings>& t, double) {
  if (!t) return make_error(t.error().code(), name_ + ": rendering " + frame_name() + ": " + t.error().detail());
  // A decode of a new sample or blend: frames that only topped up blocks
  // turning to face the camera count in frame_ms, not here.
  if (t->new_samples > 0) {
    figures_.decode_ms.push_back(t->decode_ms);
    figures_.table_ms.push_back(t->table_ms);
  }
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
