#include "common/decode/axis_positions.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace wtex::decode {

Result<AxisPositions> parse_axis_positions(const std::string& text) {
  AxisPositions out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      return make_error(ErrorCode::InvalidArgument, "--at: '" + item + "' is not NAME=VALUE");
    char* end = nullptr;
    const std::string value = item.substr(eq + 1);
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(v))
      return make_error(ErrorCode::InvalidArgument, "--at: '" + value + "' is not a finite number");
    out.emplace_back(item.substr(0, eq), v);
  }
  if (out.empty()) return make_error(ErrorCode::InvalidArgument, "--at: no NAME=VALUE given");
  return out;
}

Status apply_axis_positions(const std::vector<container::SamplingAxis>& axes, const AxisPositions& at,
                            std::vector<double>& positions) {
  positions.resize(axes.size(), 0.0);
  for (const auto& [name, value] : at) {
    size_t a = 0;
    while (a < axes.size() && axes[a].name != name) ++a;
    if (a == axes.size()) {
      std::string names;
      for (const auto& axis : axes) names += (names.empty() ? "" : ", ") + axis.name;
      return make_error(ErrorCode::InvalidArgument, "no sampling axis named '" + name + "' (the container has: " +
                                                        (names.empty() ? std::string("none") : names) + ")");
    }
    if (!std::isfinite(value)) return make_error(ErrorCode::InvalidArgument, name + ": not a finite number");
    positions[a] = value;
  }
  return ok_status();
}

Result<std::vector<double>> grid_point_positions(const std::vector<container::SamplingAxis>& axes,
                                                 uint64_t flat_index) {
  std::vector<double> out(axes.size(), 0.0);
  uint64_t rem = flat_index;
  for (size_t a = axes.size(); a-- > 0;) {
    const uint64_t n = axes[a].values.size();
    if (n == 0) return make_error(ErrorCode::InvalidData, "sampling axis '" + axes[a].name + "' has no values");
    out[a] = axes[a].values[rem % n];  // n >= 1 checked above
    rem /= n;
  }
  if (rem != 0) return make_error(ErrorCode::OutOfBounds, "grid point " + std::to_string(flat_index) + " is beyond the grid");
  return out;
}

}  // namespace wtex::decode
