#include "runtime/frame_governor.h"

#include <algorithm>
#include <cmath>

namespace wtex::runtime {

namespace {
constexpr size_t kDecodeHistory = 4;  // frames whose largest decode predicts the next one's
}

FrameGovernor::FrameGovernor(double budget_ms, double min_scale)
    : budget_ms_(budget_ms), min_scale_(std::clamp(min_scale, 0.05, 1.0)) {}

double FrameGovernor::next_scale(bool moving) const {
  if (!enabled() || !moving) return 1.0;
  // Nothing measured yet: the first frame of a move starts at full scale.
  if (!(draw_per_area_ > 0)) return 1.0;
  double decode = 0;
  for (double d : decode_ms_) decode = std::max(decode, d);
  // What the draw may take; when the decode alone fills the budget the
  // smallest scale is the best the governor can do.
  const double draw_budget = budget_ms_ - decode;
  if (!(draw_budget > 0)) return min_scale_;
  // draw(s) = draw_per_area * s²  =>  s = sqrt(draw_budget / draw_per_area);
  // both positive here (checked above), so the sqrt argument is positive.
  const double s = std::sqrt(draw_budget / draw_per_area_);
  return std::clamp(s, min_scale_, 1.0);
}

void FrameGovernor::record(double scale, double decode_ms, double draw_ms) {
  if (!enabled()) return;
  // scale >= min_scale_ > 0 for frames the governor chose; a frame without
  // timestamps (draw_ms 0) measures nothing.
  if (scale > 0 && draw_ms > 0) draw_per_area_ = draw_ms / (scale * scale);
  decode_ms_.push_back(std::max(0.0, decode_ms));
  while (decode_ms_.size() > kDecodeHistory) decode_ms_.pop_front();
}

}  // namespace wtex::runtime
