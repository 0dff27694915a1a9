#include "runtime/window/plot_axis.h"

#include <algorithm>
#include <cmath>

namespace wtex::runtime::window {

PlotAxis plot_axis(double data_lo, double data_hi, int max_ticks) {
  max_ticks = std::max(max_ticks, 2);
  if (data_hi < data_lo) std::swap(data_lo, data_hi);
  // An empty span still needs a width to divide by: a tenth of the value, or 1.
  double span = data_hi - data_lo;
  if (span <= 1e-9 * std::max(1.0, std::abs(data_hi))) {
    const double pad = std::max(std::abs(data_hi) * 0.05, 0.5);
    data_lo -= pad, data_hi += pad, span = data_hi - data_lo;
  }
  // span > 0 here, so log10 is defined; the step is the smallest 1/2/5 × 10^k
  // that needs no more than max_ticks ticks.
  const double raw = span / double(max_ticks - 1);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * decade;
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw) {
      step = m * decade;
      break;
    }
  PlotAxis a;
  a.step = step;
  a.lo = std::floor(data_lo / step) * step;  // step > 0
  a.hi = std::ceil(data_hi / step) * step;
  for (double t = a.lo; t <= a.hi + step * 1e-6; t += step) a.ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  return a;
}

}  // namespace wtex::runtime::window
