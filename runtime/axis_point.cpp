#include "runtime/axis_point.h"

#include <cmath>
#include <map>
#include <string>

namespace wtex::runtime {

namespace {
Status set_light_axis(const std::vector<container::SamplingAxis>& axes, const char* word, const char* option,
                      double value, std::vector<double>& positions) {
  if (!std::isfinite(value)) return make_error(ErrorCode::InvalidArgument, std::string(option) + " is not finite");
  std::string light_axes;
  for (size_t a = 0; a < axes.size(); ++a) {
    if (axes[a].role != container::AxisRole::Light) continue;
    if (axes[a].name.find(word) != std::string::npos) {
      positions[a] = value;
      return ok_status();
    }
    light_axes += (light_axes.empty() ? "" : ", ") + axes[a].name;
  }
  return make_error(ErrorCode::InvalidArgument, std::string(option) + ": the container has no light axis named *" +
                                                    word + "* (light axes: " +
                                                    (light_axes.empty() ? std::string("none") : light_axes) + ")");
}
}  // namespace

Status apply_light_direction(const std::vector<container::SamplingAxis>& axes, std::optional<double> azimuth_deg,
                             std::optional<double> zenith_deg, std::vector<double>& positions) {
  positions.resize(axes.size(), 0.0);
  if (azimuth_deg) WTEX_TRY(set_light_axis(axes, "azimuth", "--light-azimuth", *azimuth_deg, positions));
  if (zenith_deg) WTEX_TRY(set_light_axis(axes, "zenith", "--light-zenith", *zenith_deg, positions));
  return ok_status();
}

Result<std::vector<LightShare>> lights_of_blend(const nlohmann::json& grid_points,
                                                const std::vector<decode::GridWeight>& weights) {
  std::map<uint32_t, double> shares;
  for (const decode::GridWeight& w : weights) {
    if (!grid_points.is_array() || w.flat_index >= grid_points.size()) continue;
    const nlohmann::json& p = grid_points[w.flat_index];
    if (!p.is_object() || !p.contains("lights") || !p["lights"].is_array()) continue;
    for (const auto& l : p["lights"]) {
      if (!l.is_number_integer() || l.get<int64_t>() < 0 || l.get<int64_t>() > int64_t(UINT32_MAX))
        return make_error(ErrorCode::InvalidData, "metadata extra.grid_points lists a light that is not an index");
      shares[l.get<uint32_t>()] += w.weight;
    }
  }
  std::vector<LightShare> out;
  for (const auto& [light, share] : shares)
    if (share >= 1e-6) out.push_back({light, share});
  return out;
}

}  // namespace wtex::runtime
