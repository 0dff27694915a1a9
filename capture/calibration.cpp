// Calibration file reader (see calibration.h).
#include "capture/calibration.h"

#include <cmath>

#include "common/core/atomic_file.h"
#include "common/session/session_io.h"

namespace wtex::capture {

namespace {

// Same tolerance as the session validator: the 3x3 block is a rotation when
// R^T R = I within 1e-6 and det R > 0.
Status check_rigid(const glm::dmat4& m, const std::string& what) {
  const glm::dmat3 r(m);
  const glm::dmat3 rtr = glm::transpose(r) * r;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      if (std::fabs(rtr[a][b] - (a == b ? 1.0 : 0.0)) > 1e-6 || glm::determinant(r) <= 0)
        return make_error(ErrorCode::InvalidData,
                          what + ": camera.turntable.base_pose: the upper 3x3 block is not a rotation "
                                 "(object-to-camera poses are rigid)");
  if (m[0][3] != 0 || m[1][3] != 0 || m[2][3] != 0 || m[3][3] != 1)
    return make_error(ErrorCode::InvalidData, what + ": camera.turntable.base_pose: the last row must be [0, 0, 0, 1]");
  return ok_status();
}

}  // namespace

Result<Calibration> calibration_from_json(const nlohmann::json& j, const std::string& what) {
  auto bad = [&](const std::string& m) { return make_error(ErrorCode::InvalidData, what + ": " + m); };
  if (!j.is_object()) return bad("expected a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "schema" && it.key() != "camera" && it.key() != "lights" && it.key() != "source")
      return bad(it.key() + ": unknown field");
  const nlohmann::json schema = {{"name", "wavetex-calibration"}, {"version", 1}};
  if (!j.contains("schema") || j["schema"] != schema)
    return make_error(ErrorCode::BadMagic, what + ": schema must be {\"name\": \"wavetex-calibration\", \"version\": 1}");
  if (!j.contains("camera") || !j["camera"].is_object()) return bad("camera: required object");
  const nlohmann::json& cam = j["camera"];
  if (cam.contains("poses"))
    return bad("camera.poses: a capture calibration describes the turntable (camera.turntable), not explicit poses");
  if (!cam.contains("turntable") || !cam["turntable"].is_object()) return bad("camera.turntable: required object");
  if (cam["turntable"].contains("angles_deg"))
    return bad("camera.turntable.angles_deg: the angles come from --views and --step-deg, not from the calibration");
  if (!j.contains("lights")) return bad("lights: required (the lamps' positions)");

  // Parse camera and lights with the session reader: a skeleton session
  // around them gets exactly session.json's field checks and messages.
  nlohmann::json skeleton = {{"schema", {{"name", kSessionSchemaName}, {"version", kSessionSchemaVersion}}},
                             {"kind", "image"},
                             {"mesh", "mesh.gltf"},
                             {"camera", cam},
                             {"lights", j["lights"]},
                             {"axes", {{{"name", "turntable_deg"}, {"values", {0}}, {"periodic", false}, {"unit", "deg"}}}},
                             {"images", nlohmann::json::array()}};
  skeleton["camera"]["turntable"]["angles_deg"] = {0};
  auto s = session_from_json(skeleton, what);
  if (!s) return s.error();
  Calibration c;
  c.file = what;
  c.intrinsics = s->camera->intrinsics;
  c.turntable = *s->camera->turntable;
  c.turntable.angles_deg.clear();
  c.lights = s->lights;
  if (j.contains("source")) c.source = j["source"];
  const Intrinsics& k = c.intrinsics;
  if (!(k.fx > 0 && k.fy > 0)) return bad("camera.intrinsics: fx and fy must be > 0");
  if (k.width < 1 || k.height < 1 || k.width > 16384 || k.height > 16384)
    return bad("camera.intrinsics: width and height must be 1..16384");
  const glm::dvec3& a = c.turntable.axis;
  if (!(glm::dot(a, a) > 0)) return bad("camera.turntable.axis: must be non-zero");
  WTEX_TRY(check_rigid(c.turntable.base_pose, what));
  if (c.lights.empty()) return bad("lights: at least one light is needed (the encoder's shading model uses them)");
  for (size_t i = 0; i < c.lights.size(); ++i) {
    const glm::dvec3& in = c.lights[i].intensity;
    if (!(in.x >= 0 && in.y >= 0 && in.z >= 0))
      return bad("lights[" + std::to_string(i) + "].intensity: must be >= 0");
  }
  return c;
}

Result<Calibration> load_calibration(const std::filesystem::path& path) {
  auto text = read_file(path, 16u << 20);
  if (!text) return text.error();
  const nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded()) return make_error(ErrorCode::InvalidData, path.string() + ": not valid JSON");
  return calibration_from_json(j, path.string());
}

}  // namespace wtex::capture
