#include "runtime/view_setup.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "runtime/axis_point.h"
#include "shaders/runtime_layout.h"

namespace wtex::runtime {

namespace {
using V3 = std::array<double, 3>;
V3 sub(V3 a, V3 b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(V3 a, V3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(V3 a, V3 b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
Result<V3> normalized(V3 a, const char* what) {
  const double l = std::sqrt(dot(a, a));
  if (!(l > 1e-12)) return make_error(ErrorCode::InvalidArgument, std::string(what) + " is degenerate");
  return V3{a[0] / l, a[1] / l, a[2] / l};  // l > 0 checked above
}

// Camera centre in object space: -R^T t for the rigid pose [R | t].
V3 centre_of(const std::array<double, 16>& P) {
  const V3 t{P[3], P[7], P[11]};
  V3 c{};
  for (int k = 0; k < 3; ++k) c[k] = -(P[0 * 4 + k] * t[0] + P[1 * 4 + k] * t[1] + P[2 * 4 + k] * t[2]);
  return c;
}

// Inverse of a rigid pose applied to a camera-frame point.
V3 to_object(const std::array<double, 16>& P, V3 q) {
  const V3 d{q[0] - P[3], q[1] - P[7], q[2] - P[11]};
  V3 p{};
  for (int k = 0; k < 3; ++k) p[k] = P[0 * 4 + k] * d[0] + P[1 * 4 + k] * d[1] + P[2 * 4 + k] * d[2];
  return p;
}

double wrap_deg(double a) {
  a = std::fmod(a + 180.0, 360.0);
  if (a < 0) a += 360.0;
  return a - 180.0;
}

double azimuth_of(V3 c, V3 centre) {
  const V3 d = sub(c, centre);
  return std::atan2(d[0], d[2]) * 180.0 / std::numbers::pi;  // atan2 is defined everywhere
}
// The orbit's point on the sampling axes: the first view-role axis follows
// the orbit azimuth, mapped through the azimuths of the captured views of
// its first two grid points (a turntable step); other axes stay at their
// first value.
Result<std::vector<double>> orbit_axis_positions(const container::ContainerView& c, const decode::CapturedCamera& cam,
                                                 V3 centre, const nlohmann::json& grid, double az) {
  const auto& axes = c.metadata.sampling_axes;
  std::vector<double> pos;
  for (const auto& a : axes) pos.push_back(a.values.empty() ? 0.0 : a.values[0]);
  size_t va = 0;
  while (va < axes.size() && axes[va].role != container::AxisRole::View) ++va;
  if (va == axes.size() || axes[va].values.size() < 2) return pos;
  uint64_t stride = 1;
  for (size_t a = va + 1; a < axes.size(); ++a) stride *= axes[a].values.size();
  auto is_view = [](const nlohmann::json& p) {
    return p.is_object() && p.contains("view") && p["view"].is_number_integer() && p["view"].get<int64_t>() >= 0;
  };
  if (!grid.is_array() || grid.size() <= stride || !is_view(grid[0]) || !is_view(grid[stride])) return pos;
  const uint64_t v0 = grid[0]["view"].get<uint64_t>(), v1 = grid[stride]["view"].get<uint64_t>();
  if (v0 >= cam.poses.size() || v1 >= cam.poses.size()) return pos;
  const double a0 = azimuth_of(centre_of(cam.poses[v0]), centre);
  const double step = wrap_deg(azimuth_of(centre_of(cam.poses[v1]), centre) - a0);
  // A first step with no azimuth change cannot map the orbit: stay at the first sample.
  if (std::abs(step) > 1e-9)
    pos[va] = axes[va].values[0] + wrap_deg(az - a0) / step * (axes[va].values[1] - axes[va].values[0]);
  return pos;
}

struct AxisPlacement {
  std::vector<double> positions;
  std::vector<decode::GridWeight> weights;
  std::vector<LightShare> lights;
};

// Applies the request's axis settings to `positions` and blends the grid
// there. A captured view that nothing moves keeps the lights its images
// were taken under.
Result<AxisPlacement> place_on_axes(const container::ContainerView& c, const ViewRequest& request,
                                    const nlohmann::json& grid, std::vector<double> positions,
                                    const std::optional<std::vector<uint32_t>>& captured_lights) {
  const auto& axes = c.metadata.sampling_axes;
  WTEX_TRY(apply_light_direction(axes, request.light_azimuth_deg, request.light_zenith_deg, positions));
  WTEX_TRY(decode::apply_axis_positions(axes, request.at, positions));
  AxisPlacement out;
  auto w = decode::interpolation_weights(axes, positions);
  if (!w) return w.error();
  out.weights = std::move(w.value());
  out.positions = std::move(positions);
  const bool moved = !request.at.empty() || request.light_azimuth_deg || request.light_zenith_deg;
  if (captured_lights && !moved) {
    for (uint32_t l : *captured_lights) out.lights.push_back({l, 1.0});
    return out;
  }
  auto l = lights_of_blend(grid, out.weights);
  if (!l) return l.error();
  out.lights = std::move(l.value());
  return out;
}
}  // namespace

std::array<double, 3> to_camera(const std::array<double, 16>& P, const std::array<double, 3>& p) {
  return {P[0] * p[0] + P[1] * p[1] + P[2] * p[2] + P[3], P[4] * p[0] + P[5] * p[1] + P[6] * p[2] + P[7],
          P[8] * p[0] + P[9] * p[1] + P[10] * p[2] + P[11]};
}

namespace {

// The mesh's bounding sphere: the orbit centre and the depth range.
struct Sphere {
  V3 centre{0, 0, 0};
  double radius = 1;
};

Sphere mesh_sphere(const container::ContainerView& c) {
  V3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (size_t i = 0; i + 2 < c.mesh.positions.size(); i += 3)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], double(c.mesh.positions[i + k]));
      hi[k] = std::max(hi[k], double(c.mesh.positions[i + k]));
    }
  Sphere sp;
  sp.centre = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  sp.radius = std::max(1e-6, std::sqrt(dot(sub(hi, lo), sub(hi, lo))) / 2);
  return sp;
}

// The orbit camera's pose and intrinsics in s (azimuth, elevation and
// distance default to captured view 0's); returns the azimuth used.
Result<double> place_orbit_camera(const decode::CapturedCamera& cam, const Sphere& sp, const ViewRequest& request,
                                  double sx, ViewSetup& s) {
  const V3 c0 = centre_of(cam.poses[0]);
  const V3 d0 = sub(c0, sp.centre);
  const double dist0 = std::sqrt(dot(d0, d0));
  const double az0 = azimuth_of(c0, sp.centre);
  // asin argument clamped: rounding can put |d.y/|d|| a hair above 1.
  const double el0 = dist0 > 0 ? std::asin(std::clamp(d0[1] / dist0, -1.0, 1.0)) * 180.0 / std::numbers::pi : 0.0;
  const double az = request.azimuth_deg.value_or(az0), el = request.elevation_deg.value_or(el0);
  const double dist = request.distance.value_or(dist0 > 0 ? dist0 : 3 * sp.radius);
  if (!(dist > 0)) return make_error(ErrorCode::InvalidArgument, "--distance must be positive");
  const double ar = az * std::numbers::pi / 180, er = el * std::numbers::pi / 180;
  const V3 target{sp.centre[0] + request.target_offset[0], sp.centre[1] + request.target_offset[1],
                  sp.centre[2] + request.target_offset[2]};
  const V3 eye{target[0] + dist * std::cos(er) * std::sin(ar), target[1] + dist * std::sin(er),
               target[2] + dist * std::cos(er) * std::cos(ar)};
  auto f = normalized(sub(target, eye), "orbit view direction");
  if (!f) return f.error();
  // Straight up or down: any horizontal axis does as the image x axis.
  V3 up{0, 1, 0};
  if (std::abs(f.value()[1]) > 0.999999) up = {0, 0, 1};
  auto x = normalized(cross(f.value(), up), "orbit camera x axis");
  if (!x) return x.error();
  const V3 y = cross(f.value(), x.value());
  const V3 z = f.value();
  for (int k = 0; k < 3; ++k) {
    s.pose[0 * 4 + k] = x.value()[k];
    s.pose[1 * 4 + k] = y[k];
    s.pose[2 * 4 + k] = z[k];
  }
  s.pose[3] = -dot(x.value(), eye);
  s.pose[7] = -dot(y, eye);
  s.pose[11] = -dot(z, eye);
  s.pose[15] = 1;
  s.fx = cam.fx * sx;
  s.fy = cam.fx * sx * (cam.fy / cam.fx);  // square pixels as captured; fx > 0 checked
  s.cx = 0.5 * s.width;
  s.cy = 0.5 * s.height;
  return az;
}

// The lights drawn, in object coordinates, each scaled by its share.
Status add_frame_lights(const std::vector<LightShare>& lights_on, const std::vector<decode::RigLight>& rig,
                        bool requested, ViewSetup& s) {
  // The shaders hold at most WTEX_MAX_LIGHTS lights (runtime_layout.h); more
  // would be dropped from the GPU image but not from the CPU reference.
  if (lights_on.size() > WTEX_MAX_LIGHTS)
    return make_error(requested ? ErrorCode::InvalidArgument : ErrorCode::LimitExceeded,
                      std::to_string(lights_on.size()) + " lights are on; the runtime shades at most " +
                          std::to_string(WTEX_MAX_LIGHTS));
  for (const LightShare& on : lights_on) {
    const uint32_t li = on.light;
    if (li >= rig.size())
      return make_error(requested ? ErrorCode::InvalidArgument : ErrorCode::InvalidData,
                        "light " + std::to_string(li) + " is not one of the " + std::to_string(rig.size()) +
                            " lights in metadata extra.lights");
    const decode::RigLight& l = rig[li];
    FrameLight fl;
    fl.position = l.camera_frame ? to_object(s.pose, l.position) : l.position;
    for (int k = 0; k < 3; ++k) fl.intensity[k] = l.intensity[k] * on.share;
    s.lights.push_back(fl);
  }
  return ok_status();
}

}  // namespace

Result<ViewSetup> setup_view(const container::ContainerView& c, const ViewRequest& request) {
  auto cam_r = decode::captured_camera(c.metadata.extra);
  if (!cam_r) return cam_r.error();
  const decode::CapturedCamera& cam = cam_r.value();
  if (cam.poses.empty()) return make_error(ErrorCode::InvalidData, "metadata extra.camera records no poses");
  auto lights_r = decode::rig_lights(c.metadata.extra);
  if (!lights_r) return lights_r.error();
  const Sphere sp = mesh_sphere(c);
  static const nlohmann::json kNone = nlohmann::json::array();
  const nlohmann::json& grid = c.metadata.extra.contains("grid_points") ? c.metadata.extra["grid_points"] : kNone;
  ViewSetup s;
  s.width = request.width ? request.width : cam.width;
  s.height = request.height ? request.height : cam.height;
  // Same field of view at another resolution: scale the intrinsics.
  const double sx = double(s.width) / cam.width, sy = double(s.height) / cam.height;  // sizes >= 1 (checked)
  std::vector<double> positions;
  std::optional<std::vector<uint32_t>> captured_lights;  // --view-index: the lights its images were taken under
  if (request.view_index) {
    auto v = decode::captured_view(c.metadata.extra, *request.view_index);
    if (!v) return v.error();
    s.pose = v->pose;
    auto p = decode::grid_point_positions(c.metadata.sampling_axes, v->grid_index);
    if (!p) return p.error();
    positions = std::move(p.value());
    captured_lights = v->lights;
    s.fx = cam.fx * sx;
    s.fy = cam.fy * sy;
    s.cx = cam.cx * sx;
    s.cy = cam.cy * sy;
  } else {
    auto az = place_orbit_camera(cam, sp, request, sx, s);
    if (!az) return az.error();
    auto p = orbit_axis_positions(c, cam, sp.centre, grid, az.value());
    if (!p) return p.error();
    positions = std::move(p.value());
  }
  auto point = place_on_axes(c, request, grid, std::move(positions), captured_lights);
  if (!point) return point.error();
  s.weights = std::move(point->weights);
  s.axis_positions = std::move(point->positions);
  std::vector<LightShare> lights_on = std::move(point->lights);
  if (request.lights) {
    lights_on.clear();
    for (uint32_t li : *request.lights) lights_on.push_back({li, 1.0});
  }
  if (auto st = add_frame_lights(lights_on, lights_r.value(), request.lights.has_value(), s); !st) return st.error();
  s.camera_position = centre_of(s.pose);
  const V3 cc = sub(s.camera_position, sp.centre);
  const double d = std::sqrt(dot(cc, cc));
  s.near_plane = std::max(1e-4 * sp.radius, (d - 2 * sp.radius) * 0.5);
  s.far_plane = d + 2 * sp.radius;
  return s;
}

}  // namespace wtex::runtime
