// The median of timings or scores: the middle value, or the mean of the two
// middle values of an even count; 0 for none. Shared by the programs and
// benchmarks that report medians (wtex-view --timings, the window, bench_*).
#pragma once

#include <algorithm>
#include <vector>

namespace wtex {

inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);  // n >= 2 in the even case
}

}  // namespace wtex
