#include "common/decode/view_interpolation.h"

#include <cmath>
#include <string>

namespace wtex::decode {

Result<AxisBracket> bracket_on_axis(const container::SamplingAxis& axis, double position) {
  const std::vector<double>& v = axis.values;
  if (v.empty()) return make_error(ErrorCode::InvalidArgument, "sampling axis '" + axis.name + "' has no values");
  if (!std::isfinite(position))
    return make_error(ErrorCode::InvalidArgument, "position on axis '" + axis.name + "' is not finite");
  for (size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1]))
      return make_error(ErrorCode::InvalidArgument, "sampling axis '" + axis.name + "' values are not increasing");
  const uint32_t n = static_cast<uint32_t>(v.size());
  if (n == 1) return AxisBracket{0, 0, 0.0f};
  if (axis.periodic) {
    // Period = span + one (mean) step: 0..350 in 10° steps wraps at 360.
    const double step = (v.back() - v.front()) / (n - 1);  // n >= 2
    const double period = v.back() - v.front() + step;
    double p = std::fmod(position - v.front(), period);
    if (p < 0) p += period;
    p += v.front();
    for (uint32_t i = 0; i + 1 < n; ++i)
      if (p >= v[i] && p <= v[i + 1]) {
        const double gap = v[i + 1] - v[i];  // > 0, checked above
        return AxisBracket{i, i + 1, static_cast<float>((p - v[i]) / gap)};
      }
    // Between the last sample and the wrap to the first.
    const double gap = v.front() + period - v.back();  // = step > 0
    return AxisBracket{n - 1, 0, static_cast<float>((p - v.back()) / gap)};
  }
  if (position <= v.front()) return AxisBracket{0, 0, 0.0f};
  if (position >= v.back()) return AxisBracket{n - 1, n - 1, 0.0f};
  for (uint32_t i = 0; i + 1 < n; ++i)
    if (position <= v[i + 1]) {
      const double gap = v[i + 1] - v[i];  // > 0, checked above
      return AxisBracket{i, i + 1, static_cast<float>((position - v[i]) / gap)};
    }
  return AxisBracket{n - 1, n - 1, 0.0f};  // unreachable: position < v.back()
}

Result<std::vector<GridWeight>> interpolation_weights(const std::vector<container::SamplingAxis>& axes,
                                                       const std::vector<double>& positions) {
  if (positions.size() != axes.size())
    return make_error(ErrorCode::InvalidArgument, "expected " + std::to_string(axes.size()) +
                                                      " sampling-axis positions, got " + std::to_string(positions.size()));
  std::vector<GridWeight> out{{0, 1.0f}};
  for (size_t a = 0; a < axes.size(); ++a) {
    auto br = bracket_on_axis(axes[a], positions[a]);
    if (!br) return br.error();
    const AxisBracket b = br.value();
    const uint32_t n = static_cast<uint32_t>(axes[a].values.size());
    std::vector<GridWeight> next;
    for (const GridWeight& g : out) {
      const float wl = g.weight * (1.0f - b.upper_weight), wu = g.weight * b.upper_weight;
      if (b.lower == b.upper) {
        next.push_back({g.flat_index * n + b.lower, g.weight});
        continue;
      }
      if (wl > 0) next.push_back({g.flat_index * n + b.lower, wl});
      if (wu > 0) next.push_back({g.flat_index * n + b.upper, wu});
    }
    out = std::move(next);
  }
  return out;
}

namespace {
Result<std::array<double, 3>> vec3_field(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_array() || j[key].size() != 3)
    return make_error(ErrorCode::InvalidData, where + ": '" + key + "' must be an array of 3 numbers");
  std::array<double, 3> v{};
  for (int k = 0; k < 3; ++k) {
    if (!j[key][k].is_number()) return make_error(ErrorCode::InvalidData, where + ": '" + key + "' must hold numbers");
    v[k] = j[key][k].get<double>();
  }
  return v;
}
}  // namespace

Result<CapturedCamera> captured_camera(const nlohmann::json& extra) {
  const std::string where = "metadata extra.camera";
  if (!extra.is_object() || !extra.contains("camera") || !extra["camera"].is_object())
    return make_error(ErrorCode::InvalidData, where + " is missing (the container records no camera)");
  const nlohmann::json& c = extra["camera"];
  CapturedCamera out;
  for (const char* k : {"fx", "fy", "cx", "cy", "width", "height"})
    if (!c.contains(k) || !c[k].is_number()) return make_error(ErrorCode::InvalidData, where + ": '" + k + "' missing");
  out.fx = c["fx"].get<double>();
  out.fy = c["fy"].get<double>();
  out.cx = c["cx"].get<double>();
  out.cy = c["cy"].get<double>();
  const double w = c["width"].get<double>(), h = c["height"].get<double>();
  if (!(out.fx > 0) || !(out.fy > 0) || !(w >= 1 && w <= 16384) || !(h >= 1 && h <= 16384))
    return make_error(ErrorCode::InvalidData, where + ": focal lengths or image size out of range");
  out.width = static_cast<uint32_t>(w);
  out.height = static_cast<uint32_t>(h);
  if (!c.contains("poses") || !c["poses"].is_array())
    return make_error(ErrorCode::InvalidData, where + ": 'poses' missing");
  for (const nlohmann::json& p : c["poses"]) {
    if (!p.is_array() || p.size() != 4) return make_error(ErrorCode::InvalidData, where + ": a pose is not 4x4");
    std::array<double, 16> m{};
    for (int r = 0; r < 4; ++r) {
      if (!p[r].is_array() || p[r].size() != 4) return make_error(ErrorCode::InvalidData, where + ": a pose is not 4x4");
      for (int k = 0; k < 4; ++k) {
        if (!p[r][k].is_number()) return make_error(ErrorCode::InvalidData, where + ": a pose holds a non-number");
        m[r * 4 + k] = p[r][k].get<double>();
      }
    }
    out.poses.push_back(m);
  }
  return out;
}

Result<std::vector<RigLight>> rig_lights(const nlohmann::json& extra) {
  std::vector<RigLight> out;
  if (!extra.is_object() || !extra.contains("lights") || !extra["lights"].is_array())
    return make_error(ErrorCode::InvalidData, "metadata extra.lights is missing");
  for (size_t i = 0; i < extra["lights"].size(); ++i) {
    const nlohmann::json& l = extra["lights"][i];
    const std::string where = "metadata extra.lights[" + std::to_string(i) + "]";
    RigLight r;
    auto pos = vec3_field(l, "position", where);
    if (!pos) return pos.error();
    auto inten = vec3_field(l, "intensity", where);
    if (!inten) return inten.error();
    r.position = pos.value();
    r.intensity = inten.value();
    const std::string frame = l.value("frame", std::string("object"));
    if (frame != "object" && frame != "camera")
      return make_error(ErrorCode::InvalidData, where + ": frame must be 'object' or 'camera'");
    r.camera_frame = frame == "camera";
    out.push_back(r);
  }
  return out;
}

Result<CapturedView> captured_view(const nlohmann::json& extra, uint32_t view_index) {
  auto cam_r = captured_camera(extra);
  if (!cam_r) return cam_r.error();
  const CapturedCamera& cam = cam_r.value();
  if (view_index >= cam.poses.size())
    return make_error(ErrorCode::OutOfBounds, "view index " + std::to_string(view_index) + " is not below the " +
                                                  std::to_string(cam.poses.size()) + " recorded views");
  if (!extra.contains("grid_points") || !extra["grid_points"].is_array())
    return make_error(ErrorCode::InvalidData, "metadata extra.grid_points is missing");
  const nlohmann::json& g = extra["grid_points"];
  for (size_t i = 0; i < g.size(); ++i) {
    if (!g[i].is_object() || !g[i].contains("view") || !g[i]["view"].is_number_integer()) continue;
    if (g[i]["view"].get<int64_t>() != int64_t(view_index)) continue;
    CapturedView v;
    v.pose = cam.poses[view_index];
    v.grid_index = static_cast<uint32_t>(i);
    if (g[i].contains("lights") && g[i]["lights"].is_array())
      for (const nlohmann::json& l : g[i]["lights"])
        if (l.is_number_integer() && l.get<int64_t>() >= 0) v.lights.push_back(l.get<uint32_t>());
    return v;
  }
  return make_error(ErrorCode::NotFound, "no grid point was captured from view " + std::to_string(view_index));
}

}  // namespace wtex::decode
