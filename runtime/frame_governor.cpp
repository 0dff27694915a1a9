#include "runtime/frame_governor.h"

#include <algorithm>
#include <cmath>

namespace wtex::runtime {

namespace {
constexpr size_t kDecodeHistory = 4;  // decodes of a kind whose largest predicts the next one
}

FrameGovernor::FrameGovernor(double budget_ms, double min_scale)
    : budget_ms_(budget_ms), min_scale_(std::clamp(min_scale, 0.05, 1.0)) {}

double FrameGovernor::next_scale(bool moving, bool new_sample) const {
  if (!enabled() || !moving) return 1.0;
  // Nothing measured yet: the first frame of a move starts at full scale.
  if (!(last_.scale > 0 && last_.ms > 0)) return 1.0;
  double decode = 0;
  for (double d : new_sample ? new_sample_ms_ : top_up_ms_) decode = std::max(decode, d);
  // draw(s) = fixed + per_area s². Two scales: solve for both (the scales
  // differ, so the denominator is not 0), each kept >= 0; one scale: all
  // of the draw counted per area (last_.scale > 0 checked above).
  double fixed = 0, per_area = last_.ms / (last_.scale * last_.scale);
  if (other_.scale > 0) {
    const double d_area = last_.scale * last_.scale - other_.scale * other_.scale;
    const double fit = (last_.ms - other_.ms) / d_area;
    // A noisy pair (the larger scale drew faster) says nothing: keep the
    // one-scale estimate.
    if (fit > 0) {
      per_area = fit;
      fixed = std::max(0.0, last_.ms - per_area * last_.scale * last_.scale);
    }
  }
  // What the pixels may take; when the decode and the fixed part alone fill
  // the budget the smallest scale is the best the governor can do.
  const double pixel_budget = budget_ms_ - decode - fixed;
  if (!(pixel_budget > 0)) return min_scale_;
  // pixel_budget > 0 (checked) and per_area > 0 (last_.ms > 0, or a
  // positive fit), so the sqrt argument is positive.
  return std::clamp(std::sqrt(pixel_budget / per_area), min_scale_, 1.0);
}

void FrameGovernor::record(double scale, double decode_ms, double draw_ms, bool new_sample) {
  if (!enabled()) return;
  // scale >= min_scale_ > 0 for frames the governor chose; a frame without
  // timestamps (draw_ms 0) measures nothing.
  if (scale > 0 && draw_ms > 0) {
    // Scales within 5 % of each other cannot separate the two parts.
    if (std::abs(scale - last_.scale) > 0.05) other_ = last_;
    last_ = {scale, draw_ms};
  }
  std::deque<double>& history = new_sample ? new_sample_ms_ : top_up_ms_;
  history.push_back(std::max(0.0, decode_ms));
  while (history.size() > kDecodeHistory) history.pop_front();
}

}  // namespace wtex::runtime
