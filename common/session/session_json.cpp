// session.json <-> Session. Parsing checks JSON types and turns enum strings
// into enums; value ranges, files and the grid are checked by
// validate_session (session_validate.cpp), which also runs on sessions built
// in code before they are written.
#include <string>

#include "common/json/fields.h"
#include "common/session/session_io.h"

namespace wtex {

namespace jf = json_fields;
using nlohmann::json;

namespace {

Intrinsics parse_intrinsics(const json& v, const std::string& path) {
  jf::check_object(v, path, {"fx", "fy", "cx", "cy", "width", "height"});
  return Intrinsics{jf::number(v, "fx", path), jf::number(v, "fy", path),    jf::number(v, "cx", path),
                    jf::number(v, "cy", path), jf::integer(v, "width", path), jf::integer(v, "height", path)};
}

Turntable parse_turntable(const json& v, const std::string& path) {
  jf::check_object(v, path, {"axis", "centre", "base_pose", "angles_deg"});
  return Turntable{jf::vec3(v, "axis", path), jf::vec3(v, "centre", path), jf::mat4_rows(v, "base_pose", path),
                   jf::numbers(v, "angles_deg", path)};
}

Camera parse_camera(const json& v, const std::string& path) {
  jf::check_object(v, path, {"intrinsics", "poses", "turntable"});
  Camera cam;
  cam.intrinsics = parse_intrinsics(jf::require(v, "intrinsics", path), jf::join(path, "intrinsics"));
  const json* poses = jf::optional(v, "poses");
  const json* table = jf::optional(v, "turntable");
  if ((poses == nullptr) == (table == nullptr))
    jf::fail(path, "give exactly one of 'poses' (explicit 4x4 per view) or 'turntable'");
  if (table) {
    cam.turntable = parse_turntable(*table, jf::join(path, "turntable"));
    return cam;
  }
  const std::string pp = jf::join(path, "poses");
  for (size_t i = 0; i < jf::as_array(*poses, pp).size(); ++i)
    cam.poses.push_back(jf::as_mat4_rows((*poses)[i], jf::index(pp, i)));
  return cam;
}

PointLight parse_light(const json& v, const std::string& path) {
  jf::check_object(v, path, {"position", "frame", "intensity", "falloff"});
  PointLight l;
  l.position = jf::vec3(v, "position", path);
  l.frame = jf::choice(v, "frame", path, "frame", {"object", "camera"}) == "object" ? LightFrame::Object
                                                                                    : LightFrame::Camera;
  l.intensity = jf::vec3(v, "intensity", path);
  l.falloff = jf::choice(v, "falloff", path, "falloff", {"none", "inverse-square"}, "none") == "none"
                  ? LightFalloff::None
                  : LightFalloff::InverseSquare;
  return l;
}

SamplingAxis parse_axis(const json& v, const std::string& path) {
  jf::check_object(v, path, {"name", "values", "periodic", "unit"});
  return SamplingAxis{jf::string(v, "name", path), jf::numbers(v, "values", path), jf::boolean(v, "periodic", path),
                      jf::string(v, "unit", path)};
}

ImageEntry parse_image(const json& v, const std::string& path, size_t light_count) {
  jf::check_object(v, path,
                   {"file", "indices", "polarizer_deg", "exposure", "view", "lights", "transfer", "bit_depth"});
  ImageEntry e;
  e.file = jf::string(v, "file", path);
  auto format = image_format_from_path(e.file);
  if (!format) jf::fail(jf::join(path, "file"), "'" + e.file + "' must end in .exr or .png");
  e.format = *format;
  e.indices = jf::integers(v, "indices", path);
  e.polarizer_deg = jf::number(v, "polarizer_deg", path);
  e.exposure = jf::number(v, "exposure", path);
  e.view = jf::integer(v, "view", path);
  if (jf::has(v, "lights")) {
    e.lights = jf::integers(v, "lights", path);
  } else {
    for (size_t i = 0; i < light_count; ++i) e.lights.push_back(static_cast<int>(i));
  }
  // PNG must declare how its codes are encoded; EXR is float linear, and
  // may say so explicitly.
  const bool png = e.format == ImageFileFormat::Png;
  const std::string tf = jf::string(v, "transfer", path, png ? std::nullopt : std::optional<std::string>("linear"));
  auto transfer = parse_transfer_function(tf);
  if (!transfer) jf::fail(jf::join(path, "transfer"), transfer.error().detail());
  e.transfer = *transfer;
  e.bit_depth = jf::integer(v, "bit_depth", path, png ? std::nullopt : std::optional<int>(32));
  return e;
}

TexelData parse_texel(const json& v, const std::string& path) {
  jf::check_object(v, path, {"file", "dtype", "shape", "polarizer_deg"});
  return TexelData{jf::string(v, "file", path), jf::string(v, "dtype", path),
                   jf::integers<long long>(v, "shape", path), jf::numbers(v, "polarizer_deg", path)};
}

SpecularTruth parse_specular_truth(const json& v, const std::string& path) {
  jf::check_object(v, path, {"model", "ks", "sigma", "parameters"});
  SpecularTruth s;
  s.model = jf::string(v, "model", path);
  s.ks = jf::vec3(v, "ks", path);
  s.sigma = jf::number(v, "sigma", path);
  if (const json* p = jf::optional(v, "parameters")) {
    if (!p->is_object())
      jf::fail(jf::join(path, "parameters"), std::string("expected an object, got ") + p->type_name());
    s.parameters = *p;
  }
  return s;
}

GroundTruth parse_ground_truth(const json& v, const std::string& path) {
  jf::check_object(v, path, {"albedo", "specular", "noise_free_images"});
  GroundTruth g;
  g.albedo_file = jf::string(v, "albedo", path, "");
  if (const json* sp = jf::optional(v, "specular")) g.specular = parse_specular_truth(*sp, jf::join(path, "specular"));
  if (jf::has(v, "noise_free_images")) g.noise_free_images = jf::strings(v, "noise_free_images", path);
  return g;
}

// Schema first: a file from another schema or version gets that error, not a
// confusing one about some field.
void check_schema(const json& j) {
  const json& schema = jf::require(j, "schema", "");
  jf::check_object(schema, "schema", {"name", "version"});
  const std::string name = jf::string(schema, "name", "schema");
  if (name != kSessionSchemaName)
    jf::fail("schema.name", "'" + name + "' is not '" + kSessionSchemaName + "'", ErrorCode::BadMagic);
  const long long version = jf::as_integer(jf::require(schema, "version", "schema"), "schema.version",
                                           std::numeric_limits<long long>::min(),
                                           std::numeric_limits<long long>::max());
  if (version != kSessionSchemaVersion)
    jf::fail("schema.version",
             "version " + std::to_string(version) + " is not supported (this build reads " +
                 std::to_string(kSessionSchemaVersion) + ")",
             ErrorCode::UnsupportedVersion);
}

// Members required for one kind only: NotFound when that kind lacks them.
const json* member_for_kind(const json& j, const char* key, bool required) {
  return required ? &jf::require(j, key, "") : jf::optional(j, key);
}

Session parse_session(const json& j) {
  jf::check_object(j, "", {"schema", "kind", "mesh", "camera", "lights", "axes", "images", "texel", "ground_truth",
                           "calibration"});
  check_schema(j);
  Session s;
  s.kind = jf::choice(j, "kind", "", "kind", {"image", "texel"}) == "image" ? SessionKind::Image : SessionKind::Texel;
  const bool image_kind = s.kind == SessionKind::Image;
  if (const json* m = member_for_kind(j, "mesh", image_kind)) s.mesh_file = jf::as_string(*m, "mesh");
  if (const json* c = member_for_kind(j, "camera", image_kind)) s.camera = parse_camera(*c, "camera");
  const json& lights = jf::as_array(jf::require(j, "lights", ""), "lights");
  for (size_t i = 0; i < lights.size(); ++i) s.lights.push_back(parse_light(lights[i], jf::index("lights", i)));
  const json& axes = jf::as_array(jf::require(j, "axes", ""), "axes");
  for (size_t i = 0; i < axes.size(); ++i) s.axes.push_back(parse_axis(axes[i], jf::index("axes", i)));
  if (const json* images = member_for_kind(j, "images", image_kind))
    for (size_t i = 0; i < jf::as_array(*images, "images").size(); ++i)
      s.images.push_back(parse_image((*images)[i], jf::index("images", i), s.lights.size()));
  if (const json* t = member_for_kind(j, "texel", !image_kind)) s.texel = parse_texel(*t, "texel");
  if (const json* g = jf::optional(j, "ground_truth")) s.ground_truth = parse_ground_truth(*g, "ground_truth");
  if (const json* c = jf::optional(j, "calibration")) s.calibration = *c;
  return s;
}

}  // namespace

Result<Session> session_from_json(const json& j, const std::string& what) {
  return jf::read_fields(what, [&] { return parse_session(j); });
}

json session_to_json(const Session& s) {
  using jf::mat4_to_rows;
  using jf::vec3_to_json;
  json j;
  j["schema"] = {{"name", kSessionSchemaName}, {"version", kSessionSchemaVersion}};
  j["kind"] = session_kind_name(s.kind);
  if (!s.mesh_file.empty()) j["mesh"] = s.mesh_file;
  if (s.camera) {
    const Intrinsics& k = s.camera->intrinsics;
    json cam;
    cam["intrinsics"] = {{"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx},
                         {"cy", k.cy}, {"width", k.width}, {"height", k.height}};
    if (s.camera->turntable) {
      const Turntable& t = *s.camera->turntable;
      cam["turntable"] = {{"axis", vec3_to_json(t.axis)},
                          {"centre", vec3_to_json(t.centre)},
                          {"base_pose", mat4_to_rows(t.base_pose)},
                          {"angles_deg", t.angles_deg}};
    } else {
      json poses = json::array();
      for (const glm::dmat4& p : s.camera->poses) poses.push_back(mat4_to_rows(p));
      cam["poses"] = poses;
    }
    j["camera"] = cam;
  }
  j["lights"] = json::array();
  for (const PointLight& l : s.lights)
    j["lights"].push_back({{"position", vec3_to_json(l.position)},
                           {"frame", light_frame_name(l.frame)},
                           {"intensity", vec3_to_json(l.intensity)},
                           {"falloff", light_falloff_name(l.falloff)}});
  j["axes"] = json::array();
  for (const SamplingAxis& a : s.axes)
    j["axes"].push_back(
        {{"name", a.name}, {"values", a.values}, {"periodic", a.periodic}, {"unit", a.unit}});
  if (s.kind == SessionKind::Image || !s.images.empty()) {
    j["images"] = json::array();
    for (const ImageEntry& e : s.images) {
      json ej = {{"file", e.file},         {"indices", e.indices}, {"polarizer_deg", e.polarizer_deg},
                 {"exposure", e.exposure}, {"view", e.view},       {"lights", e.lights},
                 {"transfer", transfer_function_name(e.transfer)}, {"bit_depth", e.bit_depth}};
      j["images"].push_back(ej);
    }
  }
  if (s.texel)
    j["texel"] = {{"file", s.texel->file},
                  {"dtype", s.texel->dtype},
                  {"shape", s.texel->shape},
                  {"polarizer_deg", s.texel->polarizer_deg}};
  if (s.ground_truth) {
    json g = json::object();
    if (!s.ground_truth->albedo_file.empty()) g["albedo"] = s.ground_truth->albedo_file;
    if (s.ground_truth->specular) {
      const SpecularTruth& sp = *s.ground_truth->specular;
      g["specular"] = {{"model", sp.model},
                       {"ks", vec3_to_json(sp.ks)},
                       {"sigma", sp.sigma},
                       {"parameters", sp.parameters}};
    }
    if (!s.ground_truth->noise_free_images.empty())
      g["noise_free_images"] = s.ground_truth->noise_free_images;
    j["ground_truth"] = g;
  }
  if (!s.calibration.is_null()) j["calibration"] = s.calibration;
  return j;
}

}  // namespace wtex
