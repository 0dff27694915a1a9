// Tick marks for the overlay's PSNR-against-decode-time plot (Vulkan-free):
// an axis range widened to round numbers and the ticks on it.
#pragma once

#include <vector>

namespace wtex::runtime::window {

struct PlotAxis {
  double lo = 0, hi = 1;      // the drawn range: whole steps around the data
  std::vector<double> ticks;  // from lo to hi, `step` apart
  double step = 1;            // 1, 2 or 5 × a power of ten
};

// A range covering [data_lo, data_hi] with at most about `max_ticks` ticks
// at 1/2/5 × 10^k; a single value (or an empty span) gets a span of one step
// around it. max_ticks >= 2.
PlotAxis plot_axis(double data_lo, double data_hi, int max_ticks);

}  // namespace wtex::runtime::window
