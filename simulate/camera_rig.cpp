#include "simulate/camera_rig.h"

#include <cmath>
#include <numbers>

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

RigLayout build_rig_layout(const Scene& scene) {
  RigLayout out;
  out.camera.intrinsics = make_intrinsics(scene.camera);
  for (const auto& l : scene.lights) out.lights.push_back(session_light(l));
  std::vector<int> all_lights;
  for (size_t i = 0; i < scene.lights.size(); ++i) all_lights.push_back(static_cast<int>(i));

  if (scene.rig.kind == RigKind::Turntable) {
    const TurntableSpec& t = scene.rig.turntable;
    Turntable tt;
    tt.axis = t.axis;
    tt.centre = t.centre;
    tt.base_pose = look_at_pose(scene.rig.view);
    SamplingAxis axis{"turntable_deg", {}, false, "deg"};
    for (int i = 0; i < t.steps; ++i) {
      const double a = t.start_deg + t.step_deg * i;
      tt.angles_deg.push_back(a);
      axis.values.push_back(a);
      out.shots.push_back(Shot{static_cast<size_t>(i), all_lights, {i}});
    }
    // Periodic when the steps cover exactly one revolution.
    axis.periodic = t.steps > 1 && std::fabs(std::fabs(t.step_deg * t.steps) - 360.0) < 1e-9;
    out.camera.turntable = tt;
    out.axes.push_back(axis);
  } else if (scene.rig.kind == RigKind::Explicit) {
    const AxisSpec& a = scene.rig.sweep_axis;
    out.axes.push_back(SamplingAxis{a.name, a.values, a.periodic, a.unit});
    for (size_t k = 0; k < scene.rig.shots.size(); ++k) {
      out.camera.poses.push_back(look_at_pose(scene.rig.shots[k].view));
      out.shots.push_back(Shot{k, scene.rig.shots[k].lights, {static_cast<int>(k)}});
    }
  } else {
    out.camera.poses.push_back(look_at_pose(scene.rig.view));
    const AxisSpec& a = scene.rig.sweep_axis;
    out.axes.push_back(SamplingAxis{a.name, a.values, a.periodic, a.unit});
    for (size_t k = 0; k < scene.lights.size(); ++k)
      out.shots.push_back(Shot{0, {static_cast<int>(k)}, {static_cast<int>(k)}});
  }
  return out;
}

}  // namespace wtex::sim
