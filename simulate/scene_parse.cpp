#include "simulate/scene_parse.h"

#include <cmath>

#include "common/core/atomic_file.h"
#include "common/json/fields.h"
#include "simulate/rig_parse.h"

namespace wtex::sim {
namespace {

namespace jf = wtex::json_fields;
using nlohmann::json;

constexpr double kMaxCoord = kMaxSceneCoord;
constexpr int kMaxImageSide = 16384;

const std::vector<std::string> kDiffuseNames = {"lambert", "oren-nayar"};
const std::vector<std::string> kSpecularNames = {"none", "torrance-sparrow", "torrance-sparrow-full", "ward"};
const std::vector<std::string> kPatternNames = {"constant", "checker", "stripes", "heart", "noise"};
const std::vector<std::string> kEffectNames = {"shadows",       "interreflection", "polarizer_leakage", "noise",
                                               "exposure",      "pose_jitter",     "camera_response", "supersampling"};

Pattern parse_pattern(const json& obj, const std::string& path) {
  const std::string s = jf::choice(obj, "pattern", path, "pattern", kPatternNames, std::nullopt);
  for (int i = 0; i < 5; ++i)
    if (s == kPatternNames[static_cast<size_t>(i)]) return static_cast<Pattern>(i);
  jf::fail(path, "unreachable");
}

MeshSpec parse_mesh(const json& j, const std::filesystem::path& scene_file) {
  const std::string path = "mesh";
  MeshSpec m;
  if (jf::has(j, "gltf")) {
    jf::check_object(j, path, {"gltf", "subdivide"});
    const std::string rel = jf::string(j, "gltf", path, std::nullopt);
    if (rel.empty()) jf::fail("mesh.gltf", "empty path");
    m.kind = MeshKind::Gltf;
    // The face cap (kMaxSubdividedTriangles) is checked once the mesh is loaded.
    m.subdivide = jf::integer(j, "subdivide", path, 0, 0, 8);
    m.gltf = (scene_file.parent_path() / rel).lexically_normal();
    return m;
  }
  const std::string prim = jf::choice(j, "primitive", path, "primitive", {"sphere", "plane"}, std::nullopt);
  if (prim == "sphere") {
    jf::check_object(j, path, {"primitive", "radius", "rings", "segments", "centre"});
    m.kind = MeshKind::Sphere;
    m.radius = jf::number(j, "radius", path, 1.0, 1e-6, kMaxCoord);
    // 2·2048·1024 = 4 M triangles at most: plenty for any test image.
    m.rings = jf::integer(j, "rings", path, 64, 2, 1024);
    m.segments = jf::integer(j, "segments", path, 128, 3, 2048);
    m.centre = jf::vec3(j, "centre", path, glm::dvec3(0.0), -kMaxCoord, kMaxCoord);
  } else {
    jf::check_object(j, path, {"primitive", "size", "segments", "centre"});
    m.kind = MeshKind::Plane;
    const auto size = jf::numbers(j, "size", path, 1e-6, kMaxCoord, 2, 2);
    m.size = {size[0], size[1]};
    m.segments = jf::integer(j, "segments", path, 1, 1, 1024);
    m.centre = jf::vec3(j, "centre", path, glm::dvec3(0.0), -kMaxCoord, kMaxCoord);
  }
  return m;
}

LightSpec parse_light(const json& j, const std::string& path) {
  jf::check_object(j, path, {"position", "frame", "intensity", "falloff"});
  LightSpec l;
  l.position = jf::vec3(j, "position", path, std::nullopt, -kMaxCoord, kMaxCoord);
  l.frame = jf::choice(j, "frame", path, "frame", {"camera", "object"}, "camera") == "camera" ? LightFrameSpec::Camera
                                                                                             : LightFrameSpec::Object;
  l.intensity = jf::vec3(j, "intensity", path, glm::dvec3(1.0), 0, 1e9);
  l.falloff = jf::choice(j, "falloff", path, "falloff", {"none", "inverse-square"}, "none") == "none"
                  ? Falloff::None
                  : Falloff::InverseSquare;
  return l;
}

ScaleMapSpec parse_scale_map(const json& j, const std::string& path) {
  jf::check_object(j, path, {"pattern", "min", "max", "scale"});
  ScaleMapSpec r;
  r.pattern = parse_pattern(j, path);
  r.min = jf::number(j, "min", path, std::nullopt, 0, 100);
  r.max = jf::number(j, "max", path, std::nullopt, 0, 100);
  if (r.max < r.min) jf::fail(jf::join(path, "max"), "smaller than min");
  r.scale = jf::number(j, "scale", path, 4.0, 1e-3, 1e4);
  return r;
}

MaterialSpec parse_material(const json& j) {
  const std::string path = "material";
  jf::check_object(j, path, {"diffuse", "albedo", "specular"});
  MaterialSpec m;

  const json& d = jf::require(j, "diffuse", path);
  const std::string dp = "material.diffuse";
  const std::string dmodel = jf::choice(d, "model", dp, "model", kDiffuseNames, std::nullopt);
  if (dmodel == "lambert") {
    jf::check_object(d, dp, {"model"});
    m.diffuse = DiffuseModel::Lambert;
  } else {
    jf::check_object(d, dp, {"model", "sigma"});
    m.diffuse = DiffuseModel::OrenNayar;
    m.diffuse_sigma = jf::number(d, "sigma", dp, std::nullopt, 0, 10);
  }

  const json& a = jf::require(j, "albedo", path);
  const std::string ap = "material.albedo";
  const std::string source = jf::choice(a, "source", ap, "albedo source", {"texture", "procedural"}, std::nullopt);
  if (source == "texture") {
    jf::check_object(a, ap, {"source"});
    m.albedo.from_texture = true;
  } else {
    jf::check_object(a, ap, {"source", "pattern", "color_a", "color_b", "scale"});
    m.albedo.pattern = parse_pattern(a, ap);
    m.albedo.color_a = jf::vec3(a, "color_a", ap, glm::dvec3(0.8), 0, 1);
    m.albedo.color_b = jf::vec3(a, "color_b", ap, glm::dvec3(0.2), 0, 1);
    m.albedo.scale = jf::number(a, "scale", ap, 4.0, 1e-3, 1e4);
  }

  const json& s = jf::require(j, "specular", path);
  const std::string sp = "material.specular";
  const std::string smodel = jf::choice(s, "model", sp, "model", kSpecularNames, std::nullopt);
  SpecularSpec& spec = m.specular;
  if (smodel == "none") {
    jf::check_object(s, sp, {"model"});
    spec.model = SpecularModel::None;
    return m;
  }
  if (smodel == "ward") {
    jf::check_object(s, sp, {"model", "ks", "alpha_x", "alpha_y", "roughness_map", "ks_map"});
    spec.model = SpecularModel::Ward;
    spec.alpha_x = jf::number(s, "alpha_x", sp, std::nullopt, 0, 10);
    spec.alpha_y = jf::number(s, "alpha_y", sp, std::nullopt, 0, 10);
  } else if (smodel == "torrance-sparrow") {
    jf::check_object(s, sp, {"model", "ks", "sigma", "roughness_map", "ks_map"});
    spec.model = SpecularModel::TorranceSparrow;
    spec.sigma = jf::number(s, "sigma", sp, std::nullopt, 0, 10);
  } else {
    jf::check_object(s, sp, {"model", "ks", "sigma", "eta", "roughness_map", "ks_map"});
    spec.model = SpecularModel::TorranceSparrowFull;
    spec.sigma = jf::number(s, "sigma", sp, std::nullopt, 0, 10);
    // η = 1 has no reflection at all and makes the Fresnel formula 0/0.
    spec.eta = jf::number(s, "eta", sp, 1.5, 1.001, 4.0);
  }
  spec.ks = jf::vec3(s, "ks", sp, std::nullopt, 0, 1e6);
  if (jf::has(s, "roughness_map")) spec.roughness_map = parse_scale_map(s.at("roughness_map"), sp + ".roughness_map");
  if (jf::has(s, "ks_map")) spec.ks_map = parse_scale_map(s.at("ks_map"), sp + ".ks_map");
  return m;
}

// An effect is listed as `true`, `false` (explicitly off) or an object of
// parameters. Returns the parameter object, or nullptr when off.
const json* effect_params(const json& effects, const char* key) {
  if (!jf::has(effects, key)) return nullptr;
  const json& v = effects.at(key);
  static const json kEmpty = json::object();
  if (v.is_boolean()) return v.get<bool>() ? &kEmpty : nullptr;
  if (!v.is_object()) jf::fail(jf::join("effects", key), "expected true, false or an object, got " + std::string(v.type_name()));
  return &v;
}

EffectsSpec parse_effects(const json& j) {
  EffectsSpec e;
  if (!j.is_object()) jf::fail("effects", "expected an object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool known = false;
    for (const auto& n : kEffectNames) known = known || n == it.key();
    if (!known) {
      std::string list;
      for (const auto& n : kEffectNames) list += (list.empty() ? "" : ", ") + n;
      jf::fail("effects." + it.key(), "unknown effect '" + it.key() + "' (expected one of: " + list + ")");
    }
  }
  if (const json* p = effect_params(j, "shadows")) {
    jf::check_object(*p, "effects.shadows", {});
    e.shadows = true;
  }
  if (const json* p = effect_params(j, "interreflection")) {
    jf::check_object(*p, "effects.interreflection", {"samples"});
    e.interreflection = InterreflectionSpec{jf::integer(*p, "samples", "effects.interreflection", 16, 1, 4096)};
  }
  if (const json* p = effect_params(j, "supersampling")) {
    jf::check_object(*p, "effects.supersampling", {"per_axis"});
    e.supersampling = SupersamplingSpec{jf::integer(*p, "per_axis", "effects.supersampling", 4, 1, 16)};
  }
  if (const json* p = effect_params(j, "polarizer_leakage")) {
    jf::check_object(*p, "effects.polarizer_leakage", {"extinction_ratio"});
    e.extinction_ratio = jf::number(*p, "extinction_ratio", "effects.polarizer_leakage", std::nullopt, 0, 1);
  }
  if (const json* p = effect_params(j, "noise")) {
    const std::string np = "effects.noise";
    jf::check_object(*p, np, {"gain", "read_sigma"});
    NoiseSpec n;
    n.gain = jf::number(*p, "gain", np, n.gain, 0, 1e3);
    n.read_sigma = jf::number(*p, "read_sigma", np, n.read_sigma, 0, 1e3);
    e.noise = n;
  }
  if (const json* p = effect_params(j, "exposure")) {
    const std::string xp = "effects.exposure";
    jf::check_object(*p, xp, {"scale", "saturation", "bit_depth", "transfer"});
    ExposureSpec x;
    x.scale = jf::number(*p, "scale", xp, 1.0, 1e-9, 1e9);
    x.saturation = jf::number(*p, "saturation", xp, 1.0, 1e-9, 1e9);
    x.bit_depth = jf::integer(*p, "bit_depth", xp, 32, 8, 32);
    if (x.bit_depth != 8 && x.bit_depth != 16 && x.bit_depth != 32)
      jf::fail(xp + ".bit_depth", "expected 8, 16 (PNG) or 32 (float EXR), got " + std::to_string(x.bit_depth));
    x.transfer = jf::choice(*p, "transfer", xp, "transfer function", {"linear", "srgb"}, "linear");
    if (x.bit_depth == 32 && x.transfer != "linear")
      jf::fail(xp + ".transfer", "float EXR output is always linear");
    // PNG codes span [0, 1]; a clip level above full scale cannot be stored.
    if (x.bit_depth != 32 && x.saturation > 1.0)
      jf::fail(xp + ".saturation", "must be <= 1 for 8/16-bit output (1 = full scale)");
    e.exposure = x;
  }
  if (const json* p = effect_params(j, "pose_jitter")) {
    const std::string pp = "effects.pose_jitter";
    jf::check_object(*p, pp, {"rotation_deg", "translation"});
    PoseJitterSpec x;
    x.rotation_deg = jf::number(*p, "rotation_deg", pp, x.rotation_deg, 0, 45);
    x.translation = jf::number(*p, "translation", pp, x.translation, 0, kMaxCoord);
    e.pose_jitter = x;
  }
  if (const json* p = effect_params(j, "camera_response")) {
    const std::string cp = "effects.camera_response";
    jf::check_object(*p, cp, {"gamma_min", "gamma_max", "gain_sigma"});
    CameraResponseSpec c;
    c.gamma_min = jf::number(*p, "gamma_min", cp, c.gamma_min, 0.1, 10);
    c.gamma_max = jf::number(*p, "gamma_max", cp, c.gamma_max, 0.1, 10);
    if (c.gamma_max < c.gamma_min) jf::fail(cp + ".gamma_max", "smaller than gamma_min");
    c.gain_sigma = jf::number(*p, "gain_sigma", cp, c.gain_sigma, 0, 1);
    e.camera_response = c;
  }
  return e;
}

Scene parse_or_throw(const json& j, const std::filesystem::path& file) {
  jf::check_object(j, "", {"schema", "description", "mesh", "camera", "rig", "lights", "polarizer", "material",
                           "effects", "output"});
  const json& schema = jf::require(j, "schema", "");
  jf::check_object(schema, "schema", {"name", "version"});
  const std::string name = jf::string(schema, "name", "schema", std::nullopt);
  if (name != kSceneSchemaName) jf::fail("schema.name", "expected '" + std::string(kSceneSchemaName) + "', got '" + name + "'");
  const int version = jf::integer(schema, "version", "schema", std::nullopt, 0, 1 << 30);
  if (version != kSceneSchemaVersion)
    jf::fail("schema.version", "unsupported version " + std::to_string(version) + " (this build reads version " +
                                   std::to_string(kSceneSchemaVersion) + ")");

  Scene s;
  s.file = file;
  s.description = jf::string(j, "description", "", "");
  s.rig = parse_rig(jf::require(j, "rig", ""));
  const bool texel = s.rig.kind == RigKind::TexelGrid;

  if (texel) {
    if (jf::has(j, "mesh")) jf::fail("mesh", "a texel-grid rig renders a flat patch and takes no mesh");
    if (jf::has(j, "camera")) jf::fail("camera", "a texel-grid rig has no camera (directions come from the grid)");
  } else {
    s.mesh = parse_mesh(jf::require(j, "mesh", ""), file);
    const json& c = jf::require(j, "camera", "");
    jf::check_object(c, "camera", {"width", "height", "fov_y_deg"});
    s.camera.width = jf::integer(c, "width", "camera", std::nullopt, 1, kMaxImageSide);
    s.camera.height = jf::integer(c, "height", "camera", std::nullopt, 1, kMaxImageSide);
    s.camera.fov_y_deg = jf::number(c, "fov_y_deg", "camera", std::nullopt, 0.1, 170);
  }

  const json& lights = jf::require(j, "lights", "");
  if (!lights.is_array()) jf::fail("lights", "expected an array of lights");
  for (size_t i = 0; i < lights.size(); ++i) s.lights.push_back(parse_light(lights[i], jf::index("lights", i)));
  check_rig_lights(s.rig, s.lights);

  const json& pol = jf::require(j, "polarizer", "");
  jf::check_object(pol, "polarizer", {"angles_deg"});
  s.polarizer_deg = jf::numbers(pol, "angles_deg", "polarizer", -360, 360, 2, 64);
  for (size_t a = 0; a < s.polarizer_deg.size(); ++a)
    for (size_t b = 0; b < a; ++b)
      if (s.polarizer_deg[a] == s.polarizer_deg[b])
        jf::fail(jf::index("polarizer.angles_deg", a), "repeats angle " + std::to_string(s.polarizer_deg[a]));

  s.material = parse_material(jf::require(j, "material", ""));
  if (texel && s.material.albedo.from_texture)
    jf::fail("material.albedo.source", "'texture' needs a glTF mesh; a texel-grid patch takes a procedural albedo");
  if (jf::has(j, "effects")) s.effects = parse_effects(j.at("effects"));
  if (texel && (s.effects.shadows || s.effects.interreflection || s.effects.pose_jitter || s.effects.exposure ||
                s.effects.camera_response || s.effects.supersampling))
    jf::fail("effects", "a texel-grid rig supports only noise and polarizer_leakage (no geometry, no camera)");

  if (jf::has(j, "output")) {
    const json& o = j.at("output");
    jf::check_object(o, "output", {"noise_free_images", "albedo_map_size"});
    s.output.noise_free_images = jf::boolean(o, "noise_free_images", "output", false);
    s.output.albedo_map_size = jf::integer(o, "albedo_map_size", "output", 512, 1, 8192);
  }
  return s;
}

}  // namespace

Result<Scene> parse_scene_json(const json& j, const std::filesystem::path& file) {
  // Every problem of a scene file is a bad argument of wtex-simulate.
  return jf::read_fields(file.string(), [&] { return parse_or_throw(j, file); }, ErrorCode::InvalidArgument);
}

Result<Scene> parse_scene(const std::filesystem::path& path) {
  auto text = read_file(path, kMaxSceneBytes);
  if (!text.ok()) return text.error();
  json j;
  try {
    j = json::parse(text.value());
  } catch (const json::exception& e) {  // parse_error, and out_of_range for numbers beyond double (1e400)
    return make_error(ErrorCode::InvalidData, path.string() + ": not valid JSON: " + e.what());
  }
  return parse_scene_json(j, path);
}

const char* diffuse_model_name(DiffuseModel m) { return m == DiffuseModel::Lambert ? "lambert" : "oren-nayar"; }

const char* specular_model_name(SpecularModel m) {
  switch (m) {
    case SpecularModel::None: return "none";
    case SpecularModel::TorranceSparrow: return "torrance-sparrow";
    case SpecularModel::TorranceSparrowFull: return "torrance-sparrow-full";
    case SpecularModel::Ward: return "ward";
  }
  return "?";
}

const char* pattern_name(Pattern p) { return kPatternNames[static_cast<size_t>(p)].c_str(); }

}  // namespace wtex::sim
