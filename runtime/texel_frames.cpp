#include "runtime/texel_frames.h"

#include "runtime/axis_sweep.h"

namespace wtex::runtime {

TexelFrames::TexelFrames(Viewer& viewer, decode::AxisPositions at, uint32_t frames, std::string sweep, uint32_t width,
                         uint32_t height, std::string name)
    : viewer_(viewer),
      at_(std::move(at)),
      frames_(frames),
      width_(width),
      height_(height),
      sweep_(std::move(sweep)),
      name_(std::move(name)) {}

Result<std::optional<FramePlan>> TexelFrames::plan_frame() {
  decode::AxisPositions at = at_;
  if (!sweep_.empty()) {
    auto p = sweep_position(viewer_.container().metadata.sampling_axes, sweep_, next_, frames_);
    if (!p) return make_error(p.error().code(), name_ + ": " + p.error().detail());
    at.emplace_back(sweep_, p.value());  // last, so it wins over an --at of the same axis
  }
  auto view = texel_view(viewer_.container(), at);
  if (!view) return make_error(view.error().code(), name_ + ": " + view.error().detail());
  auto img = render_texel_patch(viewer_, view.value(), width_, height_);
  if (!img) return make_error(img.error().code(), name_ + ": " + img.error().detail());
  image_ = std::move(img.value());
  return std::optional<FramePlan>(FramePlan{});  // composed on the CPU: nothing for the loop to render
}

Status TexelFrames::presented(const Result<bool>& shown, double) {
  if (!shown) return make_error(shown.error().code(), name_ + ": " + shown.error().detail());
  ++next_;
  return ok_status();
}

}  // namespace wtex::runtime
