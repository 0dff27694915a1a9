#include "simulate/camera_rig.h"

#include <cmath>
#include <numbers>

#include "simulate/dome.h"

namespace wtex::sim {

Intrinsics make_intrinsics(const CameraSpec& camera) {
  Intrinsics k;
  // fov_y in (0.1°, 170°) (parser), so tan(fov/2) is in (0, 11.5): no division by 0.
  const double half = camera.fov_y_deg * std::numbers::pi / 360.0;
  k.fy = 0.5 * camera.height / std::tan(half);
  k.fx = k.fy;
  k.cx = 0.5 * camera.width;
  k.cy = 0.5 * camera.height;
  k.width = camera.width;
  k.height = camera.height;
  return k;
}

glm::dmat4 look_at_pose(const LookAt& view) {
  // The parser guarantees a forward direction and an up not parallel to it.
  const glm::dvec3 f = glm::normalize(view.target - view.eye);
  const glm::dvec3 r = glm::normalize(glm::cross(f, view.up));
  const glm::dvec3 d = glm::cross(f, r);  // image down
  glm::dmat4 pose(1.0);
  // glm is column-major: pose[col][row]. Rows of the rotation are r, d, f.
  for (int c = 0; c < 3; ++c) {
    pose[c][0] = r[c];
    pose[c][1] = d[c];
    pose[c][2] = f[c];
  }
  pose[3][0] = -glm::dot(r, view.eye);
  pose[3][1] = -glm::dot(d, view.eye);
  pose[3][2] = -glm::dot(f, view.eye);
  return pose;
}

PointLight session_light(const LightSpec& light) {
  PointLight p;
  p.position = light.position;
  p.frame = light.frame == LightFrameSpec::Camera ? LightFrame::Camera : LightFrame::Object;
  p.intensity = light.intensity;
  p.falloff = light.falloff == Falloff::InverseSquare ? LightFalloff::InverseSquare : LightFalloff::None;
  return p;
}

namespace {

// The session's turntable and its sampling axis: periodic when the steps
// cover exactly one revolution.
void add_turntable(const TurntableSpec& t, const LookAt& view, RigLayout& out) {
  Turntable tt;
  tt.axis = t.axis;
  tt.centre = t.centre;
  tt.base_pose = look_at_pose(view);
  SamplingAxis axis{"turntable_deg", {}, false, "deg"};
  for (int i = 0; i < t.steps; ++i) tt.angles_deg.push_back(t.start_deg + t.step_deg * i);
  axis.values = tt.angles_deg;
  axis.periodic = t.steps > 1 && std::fabs(std::fabs(t.step_deg * t.steps) - 360.0) < 1e-9;
  out.camera.turntable = tt;
  out.axes.push_back(axis);
}

SamplingAxis session_axis(const AxisSpec& a) { return SamplingAxis{a.name, a.values, a.periodic, a.unit}; }

void turntable_layout(const Scene& scene, RigLayout& out) {
  add_turntable(scene.rig.turntable, scene.rig.view, out);
  std::vector<int> all_lights;
  for (size_t i = 0; i < scene.lights.size(); ++i) all_lights.push_back(static_cast<int>(i));
  for (int i = 0; i < scene.rig.turntable.steps; ++i)
    out.shots.push_back(Shot{static_cast<size_t>(i), all_lights, {i}});
}

// View-major: every lamp of a step before the next step, so the primary
// rays of a view are traced once for all its lamps.
void turntable_lights_layout(const Scene& scene, RigLayout& out) {
  add_turntable(scene.rig.turntable, scene.rig.view, out);
  out.axes.push_back(session_axis(scene.rig.sweep_axis));
  for (int i = 0; i < scene.rig.turntable.steps; ++i)
    for (int k = 0; k < static_cast<int>(scene.lights.size()); ++k)
      out.shots.push_back(Shot{static_cast<size_t>(i), {k}, {i, k}});
}

void light_sweep_layout(const Scene& scene, RigLayout& out) {
  out.camera.poses.push_back(look_at_pose(scene.rig.view));
  out.axes.push_back(session_axis(scene.rig.sweep_axis));
  for (int k = 0; k < static_cast<int>(scene.lights.size()); ++k) out.shots.push_back(Shot{0, {k}, {k}});
}

void explicit_layout(const Scene& scene, RigLayout& out) {
  out.axes.push_back(session_axis(scene.rig.sweep_axis));
  for (size_t k = 0; k < scene.rig.shots.size(); ++k) {
    out.camera.poses.push_back(look_at_pose(scene.rig.shots[k].view));
    out.shots.push_back(Shot{k, scene.rig.shots[k].lights, {static_cast<int>(k)}});
  }
}

// One camera-frame lamp per (azimuth, zenith), each with the scene light's
// intensity and falloff; [turntable ×] azimuth × zenith, view-major.
void dome_layout(const Scene& scene, RigLayout& out) {
  const DomeSpec& d = scene.rig.dome;
  const glm::dmat4 base = look_at_pose(scene.rig.view);
  if (d.turntable)
    add_turntable(*d.turntable, scene.rig.view, out);
  else
    out.camera.poses.push_back(base);
  out.axes.push_back(session_axis(d.azimuth));
  out.axes.push_back(session_axis(d.zenith));
  out.lights.clear();
  for (const glm::dvec3& p : dome_lamp_positions(d, scene.rig.view)) {
    PointLight lamp = session_light(scene.lights[0]);
    lamp.frame = LightFrame::Camera;  // fixed in the lab, beside the fixed camera
    lamp.position = glm::dvec3(base * glm::dvec4(p, 1.0));
    out.lights.push_back(lamp);
  }
  const int views = d.turntable ? d.turntable->steps : 1;
  const int n_az = static_cast<int>(d.azimuth.values.size()), n_zen = static_cast<int>(d.zenith.values.size());
  for (int v = 0; v < views; ++v)
    for (int a = 0; a < n_az; ++a)
      for (int z = 0; z < n_zen; ++z) {
        std::vector<int> indices = {a, z};
        if (d.turntable) indices.insert(indices.begin(), v);
        out.shots.push_back(Shot{static_cast<size_t>(v), {a * n_zen + z}, indices});
      }
}

}  // namespace

RigLayout build_rig_layout(const Scene& scene) {
  RigLayout out;
  out.camera.intrinsics = make_intrinsics(scene.camera);
  for (const auto& l : scene.lights) out.lights.push_back(session_light(l));
  switch (scene.rig.kind) {
    case RigKind::Turntable: turntable_layout(scene, out); break;
    case RigKind::TurntableLights: turntable_lights_layout(scene, out); break;
    case RigKind::LightSweep: light_sweep_layout(scene, out); break;
    case RigKind::Explicit: explicit_layout(scene, out); break;
    case RigKind::Dome: dome_layout(scene, out); break;
    case RigKind::TexelGrid: break;  // texel sessions have no camera rig (texel_renderer.h)
  }
  return out;
}

}  // namespace wtex::sim
