// Scene description read by wtex-simulate, schema "wavetex-scene" version 1
// (docs/scene.md). These types mirror the JSON field by field; parse_scene()
// (scene_parse.h) fills them with every value range-checked, so the renderer
// never re-validates.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace wtex::sim {

inline constexpr const char* kSceneSchemaName = "wavetex-scene";
inline constexpr int kSceneSchemaVersion = 1;

// --- mesh -------------------------------------------------------------------
enum class MeshKind { Gltf, Sphere, Plane };

struct MeshSpec {
  MeshKind kind = MeshKind::Gltf;
  std::filesystem::path gltf;    // Gltf: absolute (resolved against the scene file)
  int subdivide = 0;             // Gltf: midpoint subdivision levels (mesh_subdivision.h), faces ×4 each
  double radius = 1.0;           // Sphere
  int rings = 64;                // Sphere: latitude bands (UV sphere, poles on ±y)
  int segments = 128;            // Sphere: longitude segments; Plane: quads per side
  glm::dvec3 centre{0.0};        // Sphere / Plane
  glm::dvec2 size{1.0, 1.0};     // Plane: extent along x and y, normal +z
};

// --- camera and rig ----------------------------------------------------------
struct LookAt {
  glm::dvec3 eye{0, 0, 4};
  glm::dvec3 target{0, 0, 0};
  glm::dvec3 up{0, 1, 0};
};

struct CameraSpec {
  int width = 640;
  int height = 480;
  double fov_y_deg = 30;  // vertical field of view
};

enum class RigKind {
  Turntable,        // object rotates, camera and camera-frame lights fixed
  LightSweep,       // one fixed view; image k has only light k on
  Explicit,         // a listed camera placement and set of lights per grid point
  TexelGrid,        // flat patch, light/view directions on a 4-D grid (texel session)
  TurntableLights,  // turntable × lamps fixed in the lab, one lamp on per image
  Dome,             // fixed camera, lamps on a hemisphere: [turntable ×] azimuth × zenith
};

struct AxisSpec {
  std::string name;
  std::string unit;
  std::vector<double> values;
  bool periodic = false;
};

struct TurntableSpec {
  int steps = 36;
  double step_deg = 10;
  double start_deg = 0;
  glm::dvec3 axis{0, 1, 0};
  glm::dvec3 centre{0, 0, 0};
};

// Directions on the patch's hemisphere: zenith from the patch normal (+z),
// azimuth from +x towards +y, both in degrees.
struct TexelGridSpec {
  int patch_width = 16;
  int patch_height = 16;
  AxisSpec light_azimuth, light_zenith, view_azimuth, view_zenith;
};

// Lamps on a hemisphere about `centre` (fixed in the lab, so camera-frame
// lights): zenith from `pole` in (0°, 90°], azimuth about `pole` by the
// right-hand rule, 0° towards the camera. One lamp per (azimuth, zenith).
struct DomeSpec {
  AxisSpec azimuth, zenith;  // degrees; named light_azimuth / light_zenith in the session
  double radius = 4;         // lamp distance from the centre
  glm::dvec3 centre{0.0};    // default: view.target
  glm::dvec3 pole{0, 1, 0};  // default: view.up (normalised by the parser)
  std::optional<TurntableSpec> turntable;  // a third axis, before the two light axes
};

// One grid point of an explicit rig: where the camera is and which lights are on.
struct ExplicitShot {
  LookAt view;
  std::vector<int> lights;
};

struct RigSpec {
  RigKind kind = RigKind::Turntable;
  LookAt view;              // Turntable / LightSweep / TurntableLights / Dome: base camera placement
  TurntableSpec turntable;  // Turntable / TurntableLights
  // LightSweep and TurntableLights: one value per light; Explicit: one per shot.
  AxisSpec sweep_axis;
  std::vector<ExplicitShot> shots;  // Explicit
  TexelGridSpec texel;      // TexelGrid
  DomeSpec dome;            // Dome
};

// --- lights -------------------------------------------------------------------
enum class LightFrameSpec { Camera, Object };
enum class Falloff {
  None,           // paper convention: K_d, K_s include the light (default)
  InverseSquare,  // intensity / distance²
};

struct LightSpec {
  glm::dvec3 position{0, 0, 4};
  LightFrameSpec frame = LightFrameSpec::Camera;
  glm::dvec3 intensity{1, 1, 1};
  Falloff falloff = Falloff::None;
};

// --- material ------------------------------------------------------------------
enum class DiffuseModel { Lambert, OrenNayar };
enum class SpecularModel { None, TorranceSparrow, TorranceSparrowFull, Ward };

const char* diffuse_model_name(DiffuseModel m);    // "lambert", "oren-nayar"
const char* specular_model_name(SpecularModel m);  // "none", "torrance-sparrow", ...

// Procedural patterns are functions of the texture coordinate (u, v) in
// [0,1)², repeated with period 1/scale.
enum class Pattern { Constant, Checker, Stripes, Heart, Noise };
const char* pattern_name(Pattern p);

struct AlbedoSpec {
  bool from_texture = false;  // glTF base-colour texture × base colour factor
  Pattern pattern = Pattern::Constant;
  glm::dvec3 color_a{0.8, 0.8, 0.8};  // background / first colour
  glm::dvec3 color_b{0.2, 0.2, 0.2};  // second colour / heart colour
  double scale = 4;                   // pattern repetitions per unit of u, v
};

// A parameter that varies over the surface: value(u,v) = min + (max − min) ·
// pattern(u,v), pattern in [0,1]. As a roughness map it scales σ
// (Torrance–Sparrow) or both α (Ward); as a ks map it scales ks.
struct ScaleMapSpec {
  Pattern pattern = Pattern::Stripes;
  double min = 0.5;
  double max = 1.5;
  double scale = 4;
};

struct SpecularSpec {
  SpecularModel model = SpecularModel::None;
  glm::dvec3 ks{0, 0, 0};
  double sigma = 0.1;     // Torrance–Sparrow roughness (radians)
  double eta = 1.5;       // full Torrance–Sparrow: relative refractive index
  double alpha_x = 0.1;   // Ward, along the surface tangent (texture u)
  double alpha_y = 0.2;   // Ward, along the bitangent (texture v)
  std::optional<ScaleMapSpec> roughness_map;
  // Multiplies ks: two materials (checker, stripes) or a smooth variation (noise).
  std::optional<ScaleMapSpec> ks_map;
};

struct MaterialSpec {
  DiffuseModel diffuse = DiffuseModel::Lambert;
  double diffuse_sigma = 0;  // Oren–Nayar σ (radians)
  AlbedoSpec albedo;
  SpecularSpec specular;
};

// --- effects -------------------------------------------------------------------
// Every effect is off unless the scene's "effects" object lists it.
struct InterreflectionSpec {
  int samples = 16;  // cosine-weighted bounce rays per pixel
};
// A real sensor integrates the light over each pixel's area; without this
// effect every pixel is one ray through its centre (a point sample, which
// aliases texture finer than a pixel). per_axis × per_axis rays on a regular
// sub-pixel grid, box-filtered into the pixel.
struct SupersamplingSpec {
  int per_axis = 4;
};
struct NoiseSpec {
  double gain = 0.001;   // Poisson part: variance = gain · value
  double read_sigma = 0.002;  // Gaussian read noise standard deviation
};
struct ExposureSpec {
  double scale = 1.0;       // radiance multiplier (recorded as the image's exposure)
  double saturation = 1.0;  // clip level after scaling
  int bit_depth = 32;       // 32: float EXR; 8 or 16: PNG
  std::string transfer = "linear";  // PNG: "linear" or "srgb"
};
struct PoseJitterSpec {
  double rotation_deg = 0.1;  // std. dev. of the rotation angle per view
  double translation = 0.001; // std. dev. per axis, object units
};
struct CameraResponseSpec {
  double gamma_min = 0.9, gamma_max = 1.1;  // per-image exponent, uniform
  double gain_sigma = 0.02;                 // per-image gain 1 + N(0, σ)
};

struct EffectsSpec {
  bool shadows = false;
  std::optional<InterreflectionSpec> interreflection;
  std::optional<SupersamplingSpec> supersampling;
  std::optional<double> extinction_ratio;  // polarizer_leakage
  std::optional<NoiseSpec> noise;
  std::optional<ExposureSpec> exposure;
  std::optional<PoseJitterSpec> pose_jitter;
  std::optional<CameraResponseSpec> camera_response;
};

struct OutputSpec {
  bool noise_free_images = false;  // also write ground-truth images before effects
  int albedo_map_size = 512;       // baked procedural albedo / roughness resolution
};

struct Scene {
  std::filesystem::path file;  // the scene file (for messages and relative paths)
  std::string description;
  std::optional<MeshSpec> mesh;  // absent only for texel-grid rigs
  CameraSpec camera;
  RigSpec rig;
  std::vector<LightSpec> lights;
  std::vector<double> polarizer_deg;
  MaterialSpec material;
  EffectsSpec effects;
  OutputSpec output;
};

}  // namespace wtex::sim
