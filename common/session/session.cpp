#include "common/session/session.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "common/mesh/vec_math.h"

namespace wtex {

const char* light_falloff_name(LightFalloff falloff) {
  return falloff == LightFalloff::InverseSquare ? "inverse-square" : "none";
}

const char* session_kind_name(SessionKind kind) {
  return kind == SessionKind::Texel ? "texel" : "image";
}

const char* light_frame_name(LightFrame frame) {
  return frame == LightFrame::Object ? "object" : "camera";
}

size_t view_count(const Camera& camera) {
  return camera.turntable ? camera.turntable->angles_deg.size() : camera.poses.size();
}

namespace {

glm::dmat4 turntable_pose(const Turntable& t, double angle_deg) {
  constexpr double kPi = 3.14159265358979323846;
  // Validation guarantees a non-zero axis; the fallback only keeps an
  // unvalidated Session from producing NaN.
  const glm::dvec3 axis = safe_normalize(t.axis, glm::dvec3(0, 1, 0));
  const glm::dmat4 to_centre = glm::translate(glm::dmat4(1.0), t.centre);
  const glm::dmat4 from_centre = glm::translate(glm::dmat4(1.0), -t.centre);
  const glm::dmat4 spin = glm::rotate(glm::dmat4(1.0), angle_deg * kPi / 180.0, axis);
  return t.base_pose * to_centre * spin * from_centre;
}

}  // namespace

Result<glm::dmat4> view_pose(const Camera& camera, size_t view) {
  const size_t n = view_count(camera);
  if (view >= n)
    return make_error(ErrorCode::OutOfBounds, "view " + std::to_string(view) +
                                                  " is out of range (" + std::to_string(n) +
                                                  " views)");
  if (camera.turntable) return turntable_pose(*camera.turntable, camera.turntable->angles_deg[view]);
  return camera.poses[view];
}

std::vector<glm::dmat4> all_view_poses(const Camera& camera) {
  std::vector<glm::dmat4> poses;
  for (size_t i = 0; i < view_count(camera); ++i) poses.push_back(view_pose(camera, i).value());
  return poses;
}

size_t grid_point_count(const Session& session) {
  size_t n = 1;
  for (const SamplingAxis& a : session.axes) n *= a.values.size();
  return n;
}

size_t grid_point_index(const Session& session, const std::vector<int>& indices) {
  size_t flat = 0;
  for (size_t a = 0; a < session.axes.size() && a < indices.size(); ++a)
    flat = flat * session.axes[a].values.size() + static_cast<size_t>(indices[a]);
  return flat;
}

namespace {

Result<glm::dmat4> pose_for(const Session& session, size_t light, size_t view) {
  if (light >= session.lights.size())
    return make_error(ErrorCode::OutOfBounds, "light " + std::to_string(light) +
                                                  " is out of range (" +
                                                  std::to_string(session.lights.size()) +
                                                  " lights)");
  if (!session.camera)
    return make_error(ErrorCode::InvalidArgument, "the session has no camera");
  return view_pose(*session.camera, view);
}

}  // namespace

Result<glm::dvec3> light_position_camera(const Session& session, size_t light, size_t view) {
  auto pose = pose_for(session, light, view);
  if (!pose) return pose.error();
  const PointLight& l = session.lights[light];
  if (l.frame == LightFrame::Camera) return l.position;
  return glm::dvec3(*pose * glm::dvec4(l.position, 1.0));
}

Result<glm::dvec3> light_position_object(const Session& session, size_t light, size_t view) {
  auto pose = pose_for(session, light, view);
  if (!pose) return pose.error();
  const PointLight& l = session.lights[light];
  if (l.frame == LightFrame::Object) return l.position;
  // Poses are validated rigid, hence invertible.
  return glm::dvec3(glm::inverse(*pose) * glm::dvec4(l.position, 1.0));
}

}  // namespace wtex
