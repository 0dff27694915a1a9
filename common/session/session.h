// Capture session, schema "wavetex-session" version 1 (docs/session.md).
// A session is a folder holding session.json, the images (or, for texel
// sessions, a tensor file) and the mesh. These types mirror session.json
// field by field; load_session() validates everything it can without
// decoding images, and load_session_image() validates each image's pixels.
//
// Coordinate conventions (OpenCV style): camera x right, y down, z forward
// (the camera looks down +z); pixel (0,0) is the top-left pixel's top-left
// corner, so pixel centres are at (x + 0.5, y + 0.5); projection is
// u = fx * X/Z + cx, v = fy * Y/Z + cy. Poses map object to camera:
// p_cam = pose * (p_obj, 1). JSON stores 4x4 matrices as 4 rows of 4.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "common/core/result.h"
#include "common/image/image.h"
#include "common/image/image_io.h"
#include "common/image/png_io.h"
#include "common/tensor/tensor.h"

namespace wtex {

inline constexpr const char* kSessionSchemaName = "wavetex-session";
inline constexpr int kSessionSchemaVersion = 1;
inline constexpr const char* kSessionFileName = "session.json";

enum class SessionKind {
  Image,  // per-exposure camera images of a mesh
  Texel,  // already rectified per-sampling-point textures (paper 3.5, 3.7)
};
const char* session_kind_name(SessionKind kind);  // "image" / "texel"

struct Intrinsics {
  double fx = 0, fy = 0;  // focal lengths in pixels (> 0)
  double cx = 0, cy = 0;  // principal point in pixels
  int width = 0, height = 0;
};

// The object sits on a turntable; view i rotates the object by angles_deg[i]
// about `axis` (object coordinates, right-hand rule) through `centre`, then
// base_pose (object-to-camera at angle 0) applies:
//   pose_i = base_pose * T(centre) * R(axis, angles_deg[i]) * T(-centre).
struct Turntable {
  glm::dvec3 axis{0, 1, 0};  // need not be unit; must be non-zero
  glm::dvec3 centre{0, 0, 0};
  glm::dmat4 base_pose{1.0};
  std::vector<double> angles_deg;  // one per view
};

struct Camera {
  Intrinsics intrinsics;
  // Exactly one of the two is used: explicit poses (one per view) when
  // `turntable` is empty, otherwise the turntable description.
  std::vector<glm::dmat4> poses;
  std::optional<Turntable> turntable;
};

size_t view_count(const Camera& camera);
// Object-to-camera pose of view i; OutOfBounds when i >= view_count.
Result<glm::dmat4> view_pose(const Camera& camera, size_t view);
// The same poses expanded to an explicit list (turntable or not).
std::vector<glm::dmat4> all_view_poses(const Camera& camera);

enum class LightFrame {
  Object,  // position in object coordinates (moves with the object)
  Camera,  // position in camera coordinates (fixed relative to the camera)
};
const char* light_frame_name(LightFrame frame);  // "object" / "camera"

enum class LightFalloff {
  None,           // the paper's convention: the light's strength does not depend on distance
  InverseSquare,  // a physical point light: strength / d^2
};
const char* light_falloff_name(LightFalloff falloff);  // "none" / "inverse-square"

struct PointLight {
  glm::dvec3 position{0.0};
  LightFrame frame = LightFrame::Camera;
  // Per colour channel, linear units. With falloff None a surface facing the
  // light receives `intensity` whatever its distance (the paper's K_d and K_s
  // include the light); with InverseSquare it receives intensity / d^2.
  glm::dvec3 intensity{1.0};
  LightFalloff falloff = LightFalloff::None;
};

// Limits of the sampling grid (validate_session, docs/session.md "axes").
// An image session's samples of one patch form the tensor (x, y, axes...)
// that the encoder transforms and the container stores: rank <= 8. A texel
// session's .npy holds (axes..., polarizer, height, width, channels): rank <= 8.
inline constexpr size_t kMaxImageSessionAxes = kMaxTensorRank - 2;
inline constexpr size_t kMaxTexelSessionAxes = kMaxTensorRank - 4;
// A grid point's flat index (last axis fastest) is a 32-bit number in the
// container (the sample part of a coefficient's packed index) and in the
// runtime, so a grid has at most 2^32 points.
inline constexpr uint64_t kMaxGridPoints = uint64_t{1} << 32;

struct SamplingAxis {
  std::string name;            // unique, non-empty
  std::vector<double> values;  // >= 2 values, finite (one value is no axis)
  bool periodic = false;       // last value wraps to the first (e.g. 0..350 deg)
  std::string unit;            // free text: "deg", "index", ...
};

struct ImageEntry {
  std::string file;          // relative to the session folder, no ".." / absolute
  std::vector<int> indices;  // one per axis, 0 <= indices[a] < axes[a].values.size()
  double polarizer_deg = 0;  // linear polarizer angle
  // Exposure multiplier (seconds, or relative to 1). load_session_image
  // divides the pixels by it, so every image is in the same radiometric unit.
  double exposure = 1.0;
  int view = 0;            // index into the camera's views (image sessions)
  std::vector<int> lights;  // indices of the lights that are on; JSON default: all
  ImageFileFormat format = ImageFileFormat::Exr;  // from the file extension
  TransferFunction transfer = TransferFunction::Linear;  // PNG only; EXR is linear
  int bit_depth = 32;  // EXR: 32 (float). PNG: 8 or 16.
};

// Texel sessions: one float32 .npy tensor of shape
//   (axes[0].size, ..., axes[n-1].size, polarizer count, height, width, channels)
// holding linear values already normalised for exposure.
struct TexelData {
  std::string file;                   // relative .npy path
  std::string dtype = "<f4";          // numpy dtype string; only "<f4" accepted
  std::vector<long long> shape;       // as declared in session.json
  std::vector<double> polarizer_deg;  // one per polarizer slice, >= 2 distinct
};

struct SpecularTruth {
  std::string model;                  // e.g. "torrance-sparrow", "ward", "none"
  glm::dvec3 ks{0.0};                 // specular albedo per channel
  double sigma = 0;                   // lobe roughness (model-specific meaning)
  nlohmann::json parameters = nlohmann::json::object();  // any other parameters
};

struct GroundTruth {
  std::string albedo_file;  // optional EXR (object texture space), "" = none
  std::optional<SpecularTruth> specular;
  // Optional noise-free rendering per image entry (same order and count as
  // Session::images); empty = none.
  std::vector<std::string> noise_free_images;
};

struct Session {
  SessionKind kind = SessionKind::Image;
  std::string mesh_file;  // relative glTF path; required for image sessions
  std::optional<Camera> camera;  // required for image sessions
  std::vector<PointLight> lights;
  std::vector<SamplingAxis> axes;
  std::vector<ImageEntry> images;  // image sessions
  std::optional<TexelData> texel;  // texel sessions
  std::optional<GroundTruth> ground_truth;
  nlohmann::json calibration;  // free-form provenance; null when absent
  // Set by load_session (the folder it came from); ignored by the writer.
  std::filesystem::path dir;
};

// Number of grid points: the product of the axis sizes.
size_t grid_point_count(const Session& session);
// Row-major flat index of an image's axis indices (last axis fastest).
size_t grid_point_index(const Session& session, const std::vector<int>& indices);

// Light position in camera coordinates for a view (applies the view pose to
// object-frame lights). OutOfBounds for bad indices.
Result<glm::dvec3> light_position_camera(const Session& session, size_t light, size_t view);
// Light position in object coordinates for a view (inverse pose for
// camera-frame lights).
Result<glm::dvec3> light_position_object(const Session& session, size_t light, size_t view);

}  // namespace wtex
