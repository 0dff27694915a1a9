#include "runtime/window/orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/decode/view_interpolation.h"

namespace wtex::runtime::window {

namespace {
using V3 = std::array<double, 3>;
constexpr double kDeg = std::numbers::pi / 180.0;
double dot(V3 a, V3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 sub(V3 a, V3 b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

// Camera centre in object space: -R^T t of the rigid pose [R | t].
V3 centre_of(const std::array<double, 16>& P) {
  V3 c{};
  for (int k = 0; k < 3; ++k) c[k] = -(P[k] * P[3] + P[4 + k] * P[7] + P[8 + k] * P[11]);
  return c;
}

// Unit camera axes (OpenCV: x right, y down) of the orbit at az/el.
void orbit_axes(double az_deg, double el_deg, V3& x, V3& y) {
  const double a = az_deg * kDeg, e = el_deg * kDeg;
  const V3 f{-std::cos(e) * std::sin(a), -std::sin(e), -std::cos(e) * std::cos(a)};  // towards the target
  // cross(f, +y), normalised: its length is cos(e), kept away from 0 by the elevation clamp.
  const double ce = std::max(std::cos(e), 1e-6);
  x = {-f[2] / ce, 0, f[0] / ce};
  y = {f[1] * x[2] - f[2] * x[1], f[2] * x[0] - f[0] * x[2], f[0] * x[1] - f[1] * x[0]};
}

V3 rotate_y(V3 p, double deg) {
  const double c = std::cos(deg * kDeg), s = std::sin(deg * kDeg);
  return {c * p[0] + s * p[2], p[1], -s * p[0] + c * p[2]};
}

// Rodrigues rotation of p about the unit axis k.
V3 rotate_axis(V3 p, V3 k, double deg) {
  const double c = std::cos(deg * kDeg), s = std::sin(deg * kDeg), kd = dot(k, p);
  const V3 kx{k[1] * p[2] - k[2] * p[1], k[2] * p[0] - k[0] * p[2], k[0] * p[1] - k[1] * p[0]};
  V3 r{};
  for (int i = 0; i < 3; ++i) r[i] = p[i] * c + kx[i] * s + k[i] * kd * (1 - c);
  return r;
}
}  // namespace

Result<CameraRig> CameraRig::make(const container::ContainerView& c) {
  auto cam = decode::captured_camera(c.metadata.extra);
  if (!cam) return cam.error();
  if (cam->poses.empty()) return make_error(ErrorCode::InvalidData, "metadata extra.camera records no poses");
  CameraRig r;
  r.c_ = &c;
  r.poses_ = cam->poses;
  r.fx_ = cam->fx;
  r.fy_ = cam->fy;
  r.cam_width_ = cam->width;
  r.cam_height_ = cam->height;
  V3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (size_t i = 0; i + 2 < c.mesh.positions.size(); i += 3)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], double(c.mesh.positions[i + k]));
      hi[k] = std::max(hi[k], double(c.mesh.positions[i + k]));
    }
  r.centre_ = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  r.radius_ = std::max(1e-6, std::sqrt(dot(sub(hi, lo), sub(hi, lo))) / 2);  // sqrt of a sum of squares
  const auto& extra = c.metadata.extra;
  if (extra.contains("grid_points") && extra["grid_points"].is_array())
    for (const auto& g : extra["grid_points"]) {
      GridPoint p;
      if (g.is_object() && g.contains("view") && g["view"].is_number_integer()) p.view = g["view"].get<int64_t>();
      if (g.is_object() && g.contains("lights") && g["lights"].is_array())
        for (const auto& l : g["lights"])
          if (l.is_number_integer() && l.get<int64_t>() >= 0) p.lights.push_back(l.get<uint32_t>());
      r.grid_.push_back(p);
    }
  for (uint32_t v = 0; v < r.poses_.size(); ++v)
    if (decode::captured_view(extra, v).ok()) r.views_with_grid_.push_back(v);
  return r;
}

OrbitCamera CameraRig::initial() const {
  OrbitCamera cam;
  if (!place_at_view(cam, views_with_grid_.empty() ? 0 : views_with_grid_[0]).ok()) cam.distance = 3 * radius_;
  return cam;
}

Status CameraRig::place_at_view(OrbitCamera& cam, uint32_t view) const {
  if (view >= poses_.size())
    return make_error(ErrorCode::OutOfBounds, "view " + std::to_string(view) + " is not one of the " +
                                                  std::to_string(poses_.size()) + " captured views");
  const V3 d = sub(centre_of(poses_[view]), centre_);
  const double dist = std::sqrt(dot(d, d));  // sum of squares
  if (!(dist > 0)) return make_error(ErrorCode::InvalidData, "captured view " + std::to_string(view) + " sits on the mesh centre");
  cam.distance = dist;
  cam.azimuth_deg = std::atan2(d[0], d[2]) / kDeg;                          // defined everywhere
  cam.elevation_deg = std::asin(std::clamp(d[1] / dist, -1.0, 1.0)) / kDeg;  // clamped: rounding can exceed 1
  cam.target_offset = {0, 0, 0};
  cam.captured_view = view;
  cam.grid_point.reset();
  cam.at.clear();  // a captured view is shown exactly: the axis settings start again from it
  return ok_status();
}

void CameraRig::orbit(OrbitCamera& cam, double daz, double del) const {
  cam.captured_view.reset();
  cam.grid_point.reset();
  // The orbit drives the view axes again: drop their slider settings.
  std::erase_if(cam.at, [&](const auto& p) {
    for (const auto& a : c_->metadata.sampling_axes)
      if (a.name == p.first) return a.role == container::AxisRole::View;
    return false;
  });
  cam.azimuth_deg = std::remainder(cam.azimuth_deg + daz, 360.0);
  // Short of the poles, where the orbit's image x axis is undefined.
  cam.elevation_deg = std::clamp(cam.elevation_deg + del, -89.0, 89.0);
}

void CameraRig::pan(OrbitCamera& cam, double dx, double dy, uint32_t width) const {
  cam.captured_view.reset();
  cam.grid_point.reset();
  V3 x, y;
  orbit_axes(cam.azimuth_deg, cam.elevation_deg, x, y);
  // Object units per pixel at the target's depth: distance / focal length
  // in pixels (fx scaled to the frame width as setup_view does; fx > 0 and
  // the capture width >= 1, checked by captured_camera).
  const double per_px = cam.distance / (fx_ * double(std::max<uint32_t>(width, 1)) / cam_width_);
  for (int k = 0; k < 3; ++k) cam.target_offset[k] -= (dx * x[k] + dy * y[k]) * per_px;
}

void CameraRig::dolly(OrbitCamera& cam, double factor) const {
  cam.captured_view.reset();
  cam.grid_point.reset();
  cam.distance = std::clamp(cam.distance * factor, 0.05 * radius_, 100 * radius_);
}

void CameraRig::move_light(OrbitCamera& cam, double dyaw, double dpitch) const {
  cam.light_yaw_deg = std::remainder(cam.light_yaw_deg + dyaw, 360.0);
  cam.light_pitch_deg = std::clamp(cam.light_pitch_deg + dpitch, -89.0, 89.0);
}

void CameraRig::frame(OrbitCamera& cam, uint32_t width, uint32_t height) const {
  cam.captured_view.reset();
  cam.grid_point.reset();
  cam.target_offset = {0, 0, 0};
  const double w = std::max<uint32_t>(width, 1), h = std::max<uint32_t>(height, 1);
  // Half fields of view as setup_view makes them: fx scaled by w / capture
  // width, fy likewise (fx, fy > 0).
  const double half_x = std::atan(cam_width_ / (2 * fx_));
  const double half_y = std::atan(h * cam_width_ / (2 * fy_ * w));
  const double half = std::min(half_x, half_y);
  cam.distance = 1.1 * radius_ / std::max(std::sin(half), 1e-6);  // sin > 0 for a half angle in (0, π/2)
}

void CameraRig::recentre(OrbitCamera& cam) const {
  cam.captured_view.reset();
  cam.grid_point.reset();
  cam.target_offset = {0, 0, 0};
}

Status CameraRig::jump_to_view(OrbitCamera& cam, uint32_t n) const {
  auto v = decode::captured_view(c_->metadata.extra, n);
  if (!v) return v.error();
  return place_at_view(cam, n);
}

Status CameraRig::step_axis(OrbitCamera& cam, uint32_t axis, int delta) const {
  const auto& axes = c_->metadata.sampling_axes;
  if (axis >= axes.size())
    return make_error(ErrorCode::OutOfBounds, "the container has " + std::to_string(axes.size()) + " sampling axes");
  uint32_t g = 0;
  if (cam.grid_point) {
    g = *cam.grid_point;
  } else {
    auto s = setup(cam, cam_width_, cam_height_);
    if (!s) return s.error();
    if (s->weights.empty()) return make_error(ErrorCode::InvalidData, "the view has no grid point");
    g = std::max_element(s->weights.begin(), s->weights.end(), [](auto& a, auto& b) { return a.weight < b.weight; })
            ->flat_index;
  }
  // Row-major flat index, last axis fastest.
  std::vector<int64_t> idx(axes.size());
  uint32_t rest = g;
  for (size_t a = axes.size(); a-- > 0;) {
    const uint32_t n = std::max<uint32_t>(uint32_t(axes[a].values.size()), 1);
    idx[a] = rest % n;
    rest /= n;
  }
  const int64_t n = std::max<int64_t>(int64_t(axes[axis].values.size()), 1);
  idx[axis] = axes[axis].periodic ? ((idx[axis] + delta) % n + n) % n : std::clamp<int64_t>(idx[axis] + delta, 0, n - 1);
  uint32_t flat = 0;
  for (size_t a = 0; a < axes.size(); ++a) flat = flat * uint32_t(std::max<size_t>(axes[a].values.size(), 1)) + uint32_t(idx[a]);
  if (flat >= grid_.size() || grid_[flat].view < 0)
    return make_error(ErrorCode::NotFound, "grid point " + std::to_string(flat) + " was not captured from a view");
  WTEX_TRY(place_at_view(cam, uint32_t(grid_[flat].view)));
  cam.grid_point = flat;
  return ok_status();
}

Result<ViewSetup> CameraRig::setup(const OrbitCamera& cam, uint32_t width, uint32_t height) const {
  ViewRequest req;
  req.width = width;
  req.height = height;
  // The axis settings (sliders, light drag, script `at`) apply after the
  // camera; on a stepped grid point they start from its values.
  const bool exact_grid_point = cam.captured_view && cam.grid_point && cam.at.empty();
  if (cam.captured_view && cam.grid_point && !cam.at.empty()) {
    auto p = decode::grid_point_positions(c_->metadata.sampling_axes, *cam.grid_point);
    if (!p) return p.error();
    for (size_t a = 0; a < p->size(); ++a) req.at.emplace_back(c_->metadata.sampling_axes[a].name, p.value()[a]);
  }
  req.at.insert(req.at.end(), cam.at.begin(), cam.at.end());
  if (cam.captured_view) {
    req.view_index = cam.captured_view;
    if (exact_grid_point && *cam.grid_point < grid_.size()) req.lights = grid_[*cam.grid_point].lights;
  } else {
    req.azimuth_deg = cam.azimuth_deg;
    req.elevation_deg = cam.elevation_deg;
    req.distance = cam.distance;
    req.target_offset = cam.target_offset;
  }
  auto s = setup_view(*c_, req);
  if (!s) return s.error();
  if (exact_grid_point) s->weights = {{*cam.grid_point, 1.0f}};
  if (cam.light_yaw_deg != 0 || cam.light_pitch_deg != 0) {
    const V3 t{centre_[0] + cam.target_offset[0], centre_[1] + cam.target_offset[1], centre_[2] + cam.target_offset[2]};
    V3 x, y;
    orbit_axes(cam.azimuth_deg, cam.elevation_deg, x, y);
    for (FrameLight& l : s->lights) {
      V3 p = rotate_y(sub(l.position, t), cam.light_yaw_deg);
      p = rotate_axis(p, x, cam.light_pitch_deg);
      l.position = {p[0] + t[0], p[1] + t[1], p[2] + t[2]};
    }
  }
  return s;
}

uint32_t CameraRig::nearest_captured_view(const std::array<double, 3>& camera_position) const {
  const V3 d = sub(camera_position, centre_);
  const double dl = std::sqrt(dot(d, d));  // sum of squares
  uint32_t best = views_with_grid_.empty() ? 0 : views_with_grid_[0];
  double best_cos = -2;
  for (uint32_t v : views_with_grid_) {
    const V3 e = sub(centre_of(poses_[v]), centre_);
    const double el = std::sqrt(dot(e, e));  // sum of squares
    if (!(dl > 0 && el > 0)) continue;       // a camera on the centre has no direction
    const double cosang = dot(d, e) / (dl * el);
    if (cosang > best_cos) {
      best_cos = cosang;
      best = v;
    }
  }
  return best;
}

}  // namespace wtex::runtime::window
