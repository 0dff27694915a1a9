#include "runtime/axis_sweep.h"

namespace wtex::runtime {

Result<double> sweep_position(const std::vector<container::SamplingAxis>& axes, const std::string& name, uint32_t i,
                              uint32_t n) {
  std::string names;
  for (const container::SamplingAxis& a : axes) {
    names += (names.empty() ? "" : ", ") + a.name;
    if (a.name != name) continue;
    if (a.values.empty()) return make_error(ErrorCode::InvalidData, "sampling axis '" + name + "' has no values");
    const double first = a.values.front(), span = a.values.back() - a.values.front();
    const size_t k = a.values.size();
    if (n <= 1 || k == 1) return first;
    if (a.periodic) {
      const double period = span + span / double(k - 1);  // k >= 2 here
      return first + period * double(i) / double(n);     // n >= 2 here
    }
    return first + span * double(i) / double(n - 1);  // n >= 2 here
  }
  return make_error(ErrorCode::InvalidArgument, "--sweep: no sampling axis named '" + name + "' (the container has: " +
                                                    (names.empty() ? std::string("none") : names) + ")");
}

}  // namespace wtex::runtime
