// From the scene's rig to the session's camera, lights, sampling axes and the
// list of shots (one rendering each, written once per polarizer angle).
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "common/session/session.h"
#include "simulate/scene.h"

namespace wtex::sim {

// Pinhole intrinsics from the vertical field of view, square pixels, principal
// point at the image centre.
Intrinsics make_intrinsics(const CameraSpec& camera);

// Object-to-camera pose (OpenCV axes: x right, y down, z forward) of a camera
// at `eye` looking at `target` with `up` pointing up in the image.
glm::dmat4 look_at_pose(const LookAt& view);

// One rendering: a view and the lights that are on, at one grid point.
struct Shot {
  size_t view = 0;
  std::vector<int> lights;
  std::vector<int> indices;  // one per sampling axis
};

struct RigLayout {
  Camera camera;
  std::vector<PointLight> lights;
  std::vector<SamplingAxis> axes;
  std::vector<Shot> shots;
};

// Image-session rigs only (turntable, turntable-lights, light-sweep,
// explicit, dome). Shots are in the session's flat grid order (last axis
// fastest), so consecutive shots share a view wherever the grid allows.
RigLayout build_rig_layout(const Scene& scene);

// Session light from a scene light (same position, frame and intensity).
PointLight session_light(const LightSpec& light);

}  // namespace wtex::sim
