#include "runtime/window/axis_controls.h"

#include <algorithm>
#include <cmath>

namespace wtex::runtime::window {

AxisRange axis_range(const container::SamplingAxis& axis) {
  if (axis.values.empty()) return {};
  const double lo = axis.values.front(), hi = axis.values.back();
  const size_t n = axis.values.size();
  // Period = span + one mean step (decode::bracket_on_axis); n >= 2 here.
  if (axis.periodic && n >= 2) return {lo, hi + (hi - lo) / double(n - 1)};
  return {lo, hi};
}

void set_axis(OrbitCamera& cam, const container::SamplingAxis& axis, double value) {
  const AxisRange r = axis_range(axis);
  if (axis.periodic && r.hi > r.lo) {
    const double period = r.hi - r.lo;  // > 0 checked
    value = r.lo + std::fmod(std::fmod(value - r.lo, period) + period, period);
  } else {
    value = std::clamp(value, r.lo, r.hi);
  }
  auto it = std::find_if(cam.at.begin(), cam.at.end(), [&](const auto& p) { return p.first == axis.name; });
  if (it != cam.at.end()) it->second = value;
  else cam.at.emplace_back(axis.name, value);
}

bool move_light_axes(OrbitCamera& cam, const std::vector<container::SamplingAxis>& axes,
                     const std::vector<double>& shown, double d_first, double d_second) {
  return move_axes_of_role(cam, axes, container::AxisRole::Light, shown, d_first, d_second);
}

bool move_axes_of_role(OrbitCamera& cam, const std::vector<container::SamplingAxis>& axes, container::AxisRole role,
                       const std::vector<double>& shown, double d_first, double d_second) {
  std::vector<size_t> chosen;  // the axes of `role`, in container order
  for (size_t a = 0; a < axes.size(); ++a)
    if (axes[a].role == role) chosen.push_back(a);
  if (chosen.empty()) return false;
  const double drag[2] = {d_first, d_second};
  for (size_t k = 0; k < std::min<size_t>(chosen.size(), 2); ++k) {
    const container::SamplingAxis& axis = axes[chosen[k]];
    const size_t n = axis.values.size();
    // Degrees move degrees; an index (or other unit) axis one mean step per 30°.
    const double step = n >= 2 ? (axis.values.back() - axis.values.front()) / double(n - 1) : 1.0;  // n >= 2 guarded
    const double per_degree = axis.units == "deg" ? 1.0 : step / 30.0;
    const double from = chosen[k] < shown.size() ? shown[chosen[k]] : (n ? axis.values.front() : 0.0);
    set_axis(cam, axis, from + drag[k] * per_degree);
  }
  return true;
}

Status set_axis_by_name(OrbitCamera& cam, const std::vector<container::SamplingAxis>& axes, const std::string& name,
                        double value) {
  for (const container::SamplingAxis& a : axes)
    if (a.name == name) {
      set_axis(cam, a, value);
      return ok_status();
    }
  std::string names;
  for (const container::SamplingAxis& a : axes) names += (names.empty() ? "" : ", ") + a.name;
  return make_error(ErrorCode::InvalidArgument,
                    "no sampling axis named '" + name + "' (the container has: " + (names.empty() ? "none" : names) + ")");
}

}  // namespace wtex::runtime::window
