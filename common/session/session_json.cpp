// session.json <-> Session. Parsing checks JSON types and turns enum strings
// into enums; value ranges, files and the grid are checked by
// validate_session (session_validate.cpp), which also runs on sessions built
// in code before they are written.
#include <new>
#include <string>

#include "common/session/json_fields.h"
#include "common/session/session_io.h"

namespace wtex {

using session_json::at;
using session_json::FieldReader;
using session_json::join;
using session_json::json;

namespace {

// WTEX_TRY for Result<T>: assigns the value or returns the error.
#define WTEX_ASSIGN(lhs, expr)                    \
  do {                                            \
    auto wtex_assign_ = (expr);                   \
    if (!wtex_assign_.ok()) return wtex_assign_.error(); \
    lhs = std::move(wtex_assign_.value());        \
  } while (0)

Result<int> to_int(const FieldReader& r, const json& v, const std::string& path) {
  auto i = r.integer(v, path);
  if (!i) return i.error();
  if (*i < -2147483647LL || *i > 2147483647LL)
    return r.error(ErrorCode::InvalidData, path, "integer out of range");
  return static_cast<int>(*i);
}

Result<std::vector<int>> to_ints(const FieldReader& r, const json& v, const std::string& path) {
  auto list = r.integers(v, path);
  if (!list) return list.error();
  std::vector<int> out;
  for (size_t i = 0; i < list->size(); ++i) {
    if ((*list)[i] < -2147483647LL || (*list)[i] > 2147483647LL)
      return r.error(ErrorCode::InvalidData, at(path, i), "integer out of range");
    out.push_back(static_cast<int>((*list)[i]));
  }
  return out;
}

Result<Intrinsics> parse_intrinsics(const FieldReader& r, const json& v, const std::string& path) {
  WTEX_TRY(r.object(v, path, {"fx", "fy", "cx", "cy", "width", "height"}));
  Intrinsics k;
  const json* m = nullptr;
  WTEX_ASSIGN(m, r.member(v, path, "fx", true));
  WTEX_ASSIGN(k.fx, r.number(*m, join(path, "fx")));
  WTEX_ASSIGN(m, r.member(v, path, "fy", true));
  WTEX_ASSIGN(k.fy, r.number(*m, join(path, "fy")));
  WTEX_ASSIGN(m, r.member(v, path, "cx", true));
  WTEX_ASSIGN(k.cx, r.number(*m, join(path, "cx")));
  WTEX_ASSIGN(m, r.member(v, path, "cy", true));
  WTEX_ASSIGN(k.cy, r.number(*m, join(path, "cy")));
  WTEX_ASSIGN(m, r.member(v, path, "width", true));
  WTEX_ASSIGN(k.width, to_int(r, *m, join(path, "width")));
  WTEX_ASSIGN(m, r.member(v, path, "height", true));
  WTEX_ASSIGN(k.height, to_int(r, *m, join(path, "height")));
  return k;
}

Result<Camera> parse_camera(const FieldReader& r, const json& v, const std::string& path) {
  WTEX_TRY(r.object(v, path, {"intrinsics", "poses", "turntable"}));
  Camera cam;
  const json* m = nullptr;
  WTEX_ASSIGN(m, r.member(v, path, "intrinsics", true));
  WTEX_ASSIGN(cam.intrinsics, parse_intrinsics(r, *m, join(path, "intrinsics")));
  const json* poses = nullptr;
  const json* table = nullptr;
  WTEX_ASSIGN(poses, r.member(v, path, "poses", false));
  WTEX_ASSIGN(table, r.member(v, path, "turntable", false));
  if ((poses == nullptr) == (table == nullptr))
    return r.error(ErrorCode::InvalidData, path,
                   "give exactly one of 'poses' (explicit 4x4 per view) or 'turntable'");
  if (poses) {
    const std::string pp = join(path, "poses");
    WTEX_TRY(r.array(*poses, pp));
    for (size_t i = 0; i < poses->size(); ++i) {
      glm::dmat4 pose;
      WTEX_ASSIGN(pose, r.mat4_rows((*poses)[i], at(pp, i)));
      cam.poses.push_back(pose);
    }
  } else {
    const std::string tp = join(path, "turntable");
    WTEX_TRY(r.object(*table, tp, {"axis", "centre", "base_pose", "angles_deg"}));
    Turntable t;
    WTEX_ASSIGN(m, r.member(*table, tp, "axis", true));
    WTEX_ASSIGN(t.axis, r.vec3(*m, join(tp, "axis")));
    WTEX_ASSIGN(m, r.member(*table, tp, "centre", true));
    WTEX_ASSIGN(t.centre, r.vec3(*m, join(tp, "centre")));
    WTEX_ASSIGN(m, r.member(*table, tp, "base_pose", true));
    WTEX_ASSIGN(t.base_pose, r.mat4_rows(*m, join(tp, "base_pose")));
    WTEX_ASSIGN(m, r.member(*table, tp, "angles_deg", true));
    WTEX_ASSIGN(t.angles_deg, r.numbers(*m, join(tp, "angles_deg")));
    cam.turntable = std::move(t);
  }
  return cam;
}

Result<PointLight> parse_light(const FieldReader& r, const json& v, const std::string& path) {
  WTEX_TRY(r.object(v, path, {"position", "frame", "intensity", "falloff"}));
  PointLight l;
  const json* m = nullptr;
  WTEX_ASSIGN(m, r.member(v, path, "position", true));
  WTEX_ASSIGN(l.position, r.vec3(*m, join(path, "position")));
  WTEX_ASSIGN(m, r.member(v, path, "frame", true));
  std::string frame;
  WTEX_ASSIGN(frame, r.string(*m, join(path, "frame")));
  if (frame == "object")
    l.frame = LightFrame::Object;
  else if (frame == "camera")
    l.frame = LightFrame::Camera;
  else
    return r.error(ErrorCode::InvalidData, join(path, "frame"),
                   "unknown frame '" + frame + "' (expected 'object' or 'camera')");
  WTEX_ASSIGN(m, r.member(v, path, "intensity", true));
  WTEX_ASSIGN(l.intensity, r.vec3(*m, join(path, "intensity")));
  WTEX_ASSIGN(m, r.member(v, path, "falloff", false));
  if (m) {
    std::string falloff;
    WTEX_ASSIGN(falloff, r.string(*m, join(path, "falloff")));
    if (falloff == "none")
      l.falloff = LightFalloff::None;
    else if (falloff == "inverse-square")
      l.falloff = LightFalloff::InverseSquare;
    else
      return r.error(ErrorCode::InvalidData, join(path, "falloff"),
                     "unknown falloff '" + falloff + "' (expected 'none' or 'inverse-square')");
  }
  return l;
}

Result<SamplingAxis> parse_axis(const FieldReader& r, const json& v, const std::string& path) {
  WTEX_TRY(r.object(v, path, {"name", "values", "periodic", "unit"}));
  SamplingAxis a;
  const json* m = nullptr;
  WTEX_ASSIGN(m, r.member(v, path, "name", true));
  WTEX_ASSIGN(a.name, r.string(*m, join(path, "name")));
  WTEX_ASSIGN(m, r.member(v, path, "values", true));
  WTEX_ASSIGN(a.values, r.numbers(*m, join(path, "values")));
  WTEX_ASSIGN(m, r.member(v, path, "periodic", true));
  WTEX_ASSIGN(a.periodic, r.boolean(*m, join(path, "periodic")));
  WTEX_ASSIGN(m, r.member(v, path, "unit", true));
  WTEX_ASSIGN(a.unit, r.string(*m, join(path, "unit")));
  return a;
}

Result<ImageEntry> parse_image(const FieldReader& r, const json& v, const std::string& path,
                               size_t light_count) {
  WTEX_TRY(r.object(v, path, {"file", "indices", "polarizer_deg", "exposure", "view", "lights",
                              "transfer", "bit_depth"}));
  ImageEntry e;
  const json* m = nullptr;
  WTEX_ASSIGN(m, r.member(v, path, "file", true));
  WTEX_ASSIGN(e.file, r.string(*m, join(path, "file")));
  auto format = image_format_from_path(e.file);
  if (!format)
    return r.error(ErrorCode::InvalidData, join(path, "file"),
                   "'" + e.file + "' must end in .exr or .png");
  e.format = *format;
  WTEX_ASSIGN(m, r.member(v, path, "indices", true));
  WTEX_ASSIGN(e.indices, to_ints(r, *m, join(path, "indices")));
  WTEX_ASSIGN(m, r.member(v, path, "polarizer_deg", true));
  WTEX_ASSIGN(e.polarizer_deg, r.number(*m, join(path, "polarizer_deg")));
  WTEX_ASSIGN(m, r.member(v, path, "exposure", true));
  WTEX_ASSIGN(e.exposure, r.number(*m, join(path, "exposure")));
  WTEX_ASSIGN(m, r.member(v, path, "view", true));
  WTEX_ASSIGN(e.view, to_int(r, *m, join(path, "view")));
  WTEX_ASSIGN(m, r.member(v, path, "lights", false));
  if (m) {
    WTEX_ASSIGN(e.lights, to_ints(r, *m, join(path, "lights")));
  } else {
    for (size_t i = 0; i < light_count; ++i) e.lights.push_back(static_cast<int>(i));
  }
  const bool png = e.format == ImageFileFormat::Png;
  // PNG must declare how its codes are encoded; EXR is float linear, and
  // may say so explicitly.
  WTEX_ASSIGN(m, r.member(v, path, "transfer", png));
  if (m) {
    std::string tf;
    WTEX_ASSIGN(tf, r.string(*m, join(path, "transfer")));
    auto parsed = parse_transfer_function(tf);
    if (!parsed) return r.error(ErrorCode::InvalidData, join(path, "transfer"), parsed.error().detail());
    e.transfer = *parsed;
  } else {
    e.transfer = TransferFunction::Linear;
  }
  WTEX_ASSIGN(m, r.member(v, path, "bit_depth", png));
  if (m) {
    WTEX_ASSIGN(e.bit_depth, to_int(r, *m, join(path, "bit_depth")));
  } else {
    e.bit_depth = 32;
  }
  return e;
}

Result<TexelData> parse_texel(const FieldReader& r, const json& v, const std::string& path) {
  WTEX_TRY(r.object(v, path, {"file", "dtype", "shape", "polarizer_deg"}));
  TexelData t;
  const json* m = nullptr;
  WTEX_ASSIGN(m, r.member(v, path, "file", true));
  WTEX_ASSIGN(t.file, r.string(*m, join(path, "file")));
  WTEX_ASSIGN(m, r.member(v, path, "dtype", true));
  WTEX_ASSIGN(t.dtype, r.string(*m, join(path, "dtype")));
  WTEX_ASSIGN(m, r.member(v, path, "shape", true));
  WTEX_ASSIGN(t.shape, r.integers(*m, join(path, "shape")));
  WTEX_ASSIGN(m, r.member(v, path, "polarizer_deg", true));
  WTEX_ASSIGN(t.polarizer_deg, r.numbers(*m, join(path, "polarizer_deg")));
  return t;
}

Result<GroundTruth> parse_ground_truth(const FieldReader& r, const json& v, const std::string& path) {
  WTEX_TRY(r.object(v, path, {"albedo", "specular", "noise_free_images"}));
  GroundTruth g;
  const json* m = nullptr;
  WTEX_ASSIGN(m, r.member(v, path, "albedo", false));
  if (m) WTEX_ASSIGN(g.albedo_file, r.string(*m, join(path, "albedo")));
  WTEX_ASSIGN(m, r.member(v, path, "specular", false));
  if (m) {
    const std::string sp = join(path, "specular");
    WTEX_TRY(r.object(*m, sp, {"model", "ks", "sigma", "parameters"}));
    SpecularTruth s;
    const json* f = nullptr;
    WTEX_ASSIGN(f, r.member(*m, sp, "model", true));
    WTEX_ASSIGN(s.model, r.string(*f, join(sp, "model")));
    WTEX_ASSIGN(f, r.member(*m, sp, "ks", true));
    WTEX_ASSIGN(s.ks, r.vec3(*f, join(sp, "ks")));
    WTEX_ASSIGN(f, r.member(*m, sp, "sigma", true));
    WTEX_ASSIGN(s.sigma, r.number(*f, join(sp, "sigma")));
    WTEX_ASSIGN(f, r.member(*m, sp, "parameters", false));
    if (f) {
      if (!f->is_object())
        return r.error(ErrorCode::InvalidData, join(sp, "parameters"),
                       std::string("expected an object, got ") + f->type_name());
      s.parameters = *f;
    }
    g.specular = std::move(s);
  }
  WTEX_ASSIGN(m, r.member(v, path, "noise_free_images", false));
  if (m) {
    const std::string np = join(path, "noise_free_images");
    WTEX_TRY(r.array(*m, np));
    for (size_t i = 0; i < m->size(); ++i) {
      std::string f;
      WTEX_ASSIGN(f, r.string((*m)[i], at(np, i)));
      g.noise_free_images.push_back(std::move(f));
    }
  }
  return g;
}

Result<Session> parse_session(const json& j, const FieldReader& r) {
  WTEX_TRY(r.object(j, "", {"schema", "kind", "mesh", "camera", "lights", "axes", "images", "texel",
                            "ground_truth", "calibration"}));
  const json* m = nullptr;
  // Schema first: a file from another schema or version gets that error,
  // not a confusing one about some field.
  WTEX_ASSIGN(m, r.member(j, "", "schema", true));
  WTEX_TRY(r.object(*m, "schema", {"name", "version"}));
  const json* f = nullptr;
  std::string name;
  WTEX_ASSIGN(f, r.member(*m, "schema", "name", true));
  WTEX_ASSIGN(name, r.string(*f, "schema.name"));
  if (name != kSessionSchemaName)
    return r.error(ErrorCode::BadMagic, "schema.name",
                   "'" + name + "' is not '" + kSessionSchemaName + "'");
  long long version = 0;
  WTEX_ASSIGN(f, r.member(*m, "schema", "version", true));
  WTEX_ASSIGN(version, r.integer(*f, "schema.version"));
  if (version != kSessionSchemaVersion)
    return r.error(ErrorCode::UnsupportedVersion, "schema.version",
                   "version " + std::to_string(version) + " is not supported (this build reads " +
                       std::to_string(kSessionSchemaVersion) + ")");

  Session s;
  std::string kind;
  WTEX_ASSIGN(m, r.member(j, "", "kind", true));
  WTEX_ASSIGN(kind, r.string(*m, "kind"));
  if (kind == "image")
    s.kind = SessionKind::Image;
  else if (kind == "texel")
    s.kind = SessionKind::Texel;
  else
    return r.error(ErrorCode::InvalidData, "kind",
                   "unknown kind '" + kind + "' (expected 'image' or 'texel')");
  const bool image_kind = s.kind == SessionKind::Image;

  WTEX_ASSIGN(m, r.member(j, "", "mesh", image_kind));
  if (m) WTEX_ASSIGN(s.mesh_file, r.string(*m, "mesh"));
  WTEX_ASSIGN(m, r.member(j, "", "camera", image_kind));
  if (m) WTEX_ASSIGN(s.camera, parse_camera(r, *m, "camera"));

  WTEX_ASSIGN(m, r.member(j, "", "lights", true));
  WTEX_TRY(r.array(*m, "lights"));
  for (size_t i = 0; i < m->size(); ++i) {
    PointLight l;
    WTEX_ASSIGN(l, parse_light(r, (*m)[i], at("lights", i)));
    s.lights.push_back(l);
  }
  WTEX_ASSIGN(m, r.member(j, "", "axes", true));
  WTEX_TRY(r.array(*m, "axes"));
  for (size_t i = 0; i < m->size(); ++i) {
    SamplingAxis a;
    WTEX_ASSIGN(a, parse_axis(r, (*m)[i], at("axes", i)));
    s.axes.push_back(std::move(a));
  }
  WTEX_ASSIGN(m, r.member(j, "", "images", image_kind));
  if (m) {
    WTEX_TRY(r.array(*m, "images"));
    for (size_t i = 0; i < m->size(); ++i) {
      ImageEntry e;
      WTEX_ASSIGN(e, parse_image(r, (*m)[i], at("images", i), s.lights.size()));
      s.images.push_back(std::move(e));
    }
  }
  WTEX_ASSIGN(m, r.member(j, "", "texel", !image_kind));
  if (m) WTEX_ASSIGN(s.texel, parse_texel(r, *m, "texel"));
  WTEX_ASSIGN(m, r.member(j, "", "ground_truth", false));
  if (m) WTEX_ASSIGN(s.ground_truth, parse_ground_truth(r, *m, "ground_truth"));
  WTEX_ASSIGN(m, r.member(j, "", "calibration", false));
  if (m) s.calibration = *m;
  return s;
}

}  // namespace

Result<Session> session_from_json(const json& j, const std::string& what) {
  const FieldReader r(what);
  try {
    return parse_session(j, r);
  } catch (const std::bad_alloc&) {
    return make_error(ErrorCode::OutOfMemory, what + ": out of host memory (std::bad_alloc)");
  } catch (const std::exception& e) {
    // The typed readers check before every get<>(), so this is a bug guard.
    return make_error(ErrorCode::InvalidData, what + ": " + e.what());
  }
}

json session_to_json(const Session& s) {
  using session_json::mat4_to_rows;
  using session_json::vec3_to_json;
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
