#include "simulate/rig_parse.h"

#include <cmath>

#include "common/json/fields.h"

namespace wtex::sim {
namespace {

namespace jf = wtex::json_fields;
using nlohmann::json;

constexpr double kMaxCoord = kMaxSceneCoord;

LookAt parse_look_at(const json& obj, const std::string& parent) {
  const std::string path = jf::join(parent, "view");
  const json& j = jf::require(obj, "view", parent);
  jf::check_object(j, path, {"eye", "target", "up"});
  LookAt v;
  v.eye = jf::vec3(j, "eye", path, std::nullopt, -kMaxCoord, kMaxCoord);
  v.target = jf::vec3(j, "target", path, glm::dvec3(0.0), -kMaxCoord, kMaxCoord);
  v.up = jf::vec3(j, "up", path, glm::dvec3(0, 1, 0), -kMaxCoord, kMaxCoord);
  const glm::dvec3 f = v.target - v.eye;
  // The camera basis needs a forward direction and an up not parallel to it.
  if (!(glm::length(f) > 1e-9)) jf::fail(jf::join(path, "target"), "equals view.eye (no viewing direction)");
  if (!(glm::length(glm::cross(f, v.up)) > 1e-9 * glm::length(f) * glm::length(v.up)))
    jf::fail(jf::join(path, "up"), "is zero or parallel to the viewing direction");
  return v;
}

// Which keys an axis object takes besides values/start/step/count.
enum class AxisKeys {
  Named,       // name, unit, periodic (light-sweep, explicit, turntable-lights)
  Periodic,    // periodic only; the name is fixed (texel-grid)
  ValuesOnly,  // nothing else: name fixed, periodic derived (dome)
};

// {"values": [...]} or {"start": a, "step": b, "count": n}, with >= 2 values:
// an axis with one value samples nothing.
AxisSpec parse_axis(const json& j, const std::string& path, AxisKeys keys, const std::string& fixed_name) {
  if (keys == AxisKeys::Named)
    jf::check_object(j, path, {"name", "unit", "values", "start", "step", "count", "periodic"});
  else if (keys == AxisKeys::Periodic)
    jf::check_object(j, path, {"values", "start", "step", "count", "periodic"});
  else
    jf::check_object(j, path, {"values", "start", "step", "count"});
  AxisSpec a;
  a.name = keys == AxisKeys::Named ? jf::string(j, "name", path) : fixed_name;
  if (a.name.empty()) jf::fail(jf::join(path, "name"), "empty axis name");
  a.unit = keys == AxisKeys::Named ? jf::string(j, "unit", path, "deg") : "deg";
  a.periodic = jf::boolean(j, "periodic", path, false);
  if (jf::has(j, "values")) {
    if (jf::has(j, "start") || jf::has(j, "step") || jf::has(j, "count"))
      jf::fail(path, "give either 'values' or 'start'/'step'/'count', not both");
    a.values = jf::numbers(j, "values", path, -kMaxCoord, kMaxCoord, 1, kMaxAxisValues);
  } else {
    const double start = jf::number(j, "start", path, std::nullopt, -kMaxCoord, kMaxCoord);
    const double step = jf::number(j, "step", path, std::nullopt, -kMaxCoord, kMaxCoord);
    const int count = jf::integer(j, "count", path, std::nullopt, 1, kMaxAxisValues);
    for (int i = 0; i < count; ++i) a.values.push_back(start + step * i);
  }
  if (a.values.size() < 2)
    jf::fail(jf::join(path, jf::has(j, "values") ? "values" : "count"),
             "a sampling axis needs at least 2 values (one value is a constant of the capture, not an axis)");
  return a;
}

void check_angle_range(const AxisSpec& a, const std::string& path, double lo, double hi) {
  for (size_t i = 0; i < a.values.size(); ++i)
    if (a.values[i] < lo || a.values[i] > hi)
      jf::fail(path + ".values[" + std::to_string(i) + "]",
               "angle " + std::to_string(a.values[i]) + " outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
                   "] degrees");
}

// steps, step_deg, start_deg, axis and centre of a turntable, from `j` at `path`.
TurntableSpec parse_turntable(const json& j, const std::string& path, const glm::dvec3& default_centre) {
  TurntableSpec t;
  t.steps = jf::integer(j, "steps", path, std::nullopt, 1, kMaxAxisValues);
  if (t.steps < 2)
    jf::fail(jf::join(path, "steps"), "a turntable needs at least 2 steps (one view is not a sampling axis)");
  t.step_deg = jf::number(j, "step_deg", path, std::nullopt, -360, 360);
  t.start_deg = jf::number(j, "start_deg", path, 0.0, -360, 360);
  t.axis = jf::vec3(j, "axis", path, glm::dvec3(0, 1, 0), -kMaxCoord, kMaxCoord);
  // Division guard for the rotation axis normalisation.
  if (!(glm::length(t.axis) > 1e-9)) jf::fail(jf::join(path, "axis"), "zero-length rotation axis");
  t.centre = jf::vec3(j, "centre", path, default_centre, -kMaxCoord, kMaxCoord);
  return t;
}

void parse_turntable_rig(const json& j, RigSpec& r) {
  jf::check_object(j, "rig", {"type", "view", "steps", "step_deg", "start_deg", "axis", "centre"});
  r.view = parse_look_at(j, "rig");
  r.turntable = parse_turntable(j, "rig", r.view.target);
}

// The object turns as on a turntable rig; `light_axis` labels the lights,
// one value each (default: light_index 0..K-1, filled by check_rig_lights).
void parse_turntable_lights_rig(const json& j, RigSpec& r) {
  jf::check_object(j, "rig", {"type", "view", "steps", "step_deg", "start_deg", "axis", "centre", "light_axis"});
  r.view = parse_look_at(j, "rig");
  r.turntable = parse_turntable(j, "rig", r.view.target);
  if (const json* a = jf::optional(j, "light_axis"))
    r.sweep_axis = parse_axis(*a, "rig.light_axis", AxisKeys::Named, "");
  else
    r.sweep_axis = AxisSpec{"light_index", "index", {}, false};
}

void parse_light_sweep_rig(const json& j, RigSpec& r) {
  jf::check_object(j, "rig", {"type", "view", "axis"});
  r.view = parse_look_at(j, "rig");
  r.sweep_axis = parse_axis(jf::require(j, "axis", "rig"), "rig.axis", AxisKeys::Named, "");
}

void parse_explicit_rig(const json& j, RigSpec& r) {
  jf::check_object(j, "rig", {"type", "shots", "axis"});
  r.sweep_axis = parse_axis(jf::require(j, "axis", "rig"), "rig.axis", AxisKeys::Named, "");
  const json& shots = jf::require(j, "shots", "rig");
  if (!shots.is_array() || shots.empty()) jf::fail("rig.shots", "expected a non-empty array of shots");
  for (size_t i = 0; i < shots.size(); ++i) {
    const std::string sp = jf::index("rig.shots", i);
    jf::check_object(shots[i], sp, {"view", "lights"});
    ExplicitShot shot;
    shot.view = parse_look_at(shots[i], sp);
    // Light indices are checked against the light list in check_rig_lights.
    shot.lights = jf::integers(shots[i], "lights", sp, 0, 1000000);
    if (shot.lights.empty() || shot.lights.size() > 1024)
      jf::fail(jf::join(sp, "lights"), "expected 1..1024 light indices, got " + std::to_string(shot.lights.size()));
    r.shots.push_back(shot);
  }
}

void parse_texel_grid_rig(const json& j, RigSpec& r) {
  jf::check_object(j, "rig", {"type", "patch", "light_azimuth", "light_zenith", "view_azimuth", "view_zenith"});
  const json& patch = jf::require(j, "patch", "rig");
  jf::check_object(patch, "rig.patch", {"width", "height"});
  r.texel.patch_width = jf::integer(patch, "width", "rig.patch", std::nullopt, 1, 4096);
  r.texel.patch_height = jf::integer(patch, "height", "rig.patch", std::nullopt, 1, 4096);
  struct Named {
    const char* key;
    AxisSpec* axis;
    double lo, hi;
  };
  // Zenith angles stay below 90°: at exactly 90° every term is 0 by
  // convention, which would put a dead slice in the tensor.
  for (Named n : {Named{"light_azimuth", &r.texel.light_azimuth, -360, 360},
                  Named{"light_zenith", &r.texel.light_zenith, 0, 89.999},
                  Named{"view_azimuth", &r.texel.view_azimuth, -360, 360},
                  Named{"view_zenith", &r.texel.view_zenith, 0, 89.999}}) {
    const std::string p = jf::join("rig", n.key);
    *n.axis = parse_axis(jf::require(j, n.key, "rig"), p, AxisKeys::Periodic, n.key);
    check_angle_range(*n.axis, p, n.lo, n.hi);
  }
}

// Lamps on a hemisphere; azimuths that make one full turn are periodic,
// zeniths never (the pole and the horizon do not meet).
void parse_dome_rig(const json& j, RigSpec& r) {
  jf::check_object(j, "rig", {"type", "view", "light_azimuth", "light_zenith", "radius", "centre", "pole", "turntable"});
  r.view = parse_look_at(j, "rig");
  DomeSpec& d = r.dome;
  d.azimuth = parse_axis(jf::require(j, "light_azimuth", "rig"), "rig.light_azimuth", AxisKeys::ValuesOnly,
                         "light_azimuth");
  check_angle_range(d.azimuth, "rig.light_azimuth", -360, 360);
  d.azimuth.periodic = covers_full_turn(d.azimuth.values);
  d.zenith = parse_axis(jf::require(j, "light_zenith", "rig"), "rig.light_zenith", AxisKeys::ValuesOnly,
                        "light_zenith");
  check_angle_range(d.zenith, "rig.light_zenith", 0, 90);
  for (size_t i = 0; i < d.zenith.values.size(); ++i)
    if (d.zenith.values[i] == 0)
      jf::fail(jf::index("rig.light_zenith.values", i),
               "zenith 0 puts the lamp on the pole for every azimuth (zeniths are in (0, 90] degrees)");
  d.radius = jf::number(j, "radius", "rig", std::nullopt, 1e-6, kMaxCoord);
  d.centre = jf::vec3(j, "centre", "rig", r.view.target, -kMaxCoord, kMaxCoord);
  d.pole = jf::vec3(j, "pole", "rig", r.view.up, -kMaxCoord, kMaxCoord);
  // Division guard for the normalisation below.
  if (!(glm::length(d.pole) > 1e-9)) jf::fail("rig.pole", "zero-length pole direction");
  d.pole = glm::normalize(d.pole);
  if (const json* t = jf::optional(j, "turntable")) {
    jf::check_object(*t, "rig.turntable", {"steps", "step_deg", "start_deg", "axis", "centre"});
    d.turntable = parse_turntable(*t, "rig.turntable", d.centre);
  }
}

void require_light_count(const std::vector<LightSpec>& lights, size_t n, const std::string& why) {
  if (lights.size() != n) jf::fail("lights", why + " (got " + std::to_string(lights.size()) + ")");
}

// One light per image, the axis naming each: light-sweep and turntable-lights.
void check_one_light_per_axis_value(RigSpec& r, const std::vector<LightSpec>& lights, const std::string& axis_path,
                                    const std::string& values_noun, const std::string& why) {
  if (r.kind == RigKind::TurntableLights && r.sweep_axis.values.empty())
    for (size_t i = 0; i < lights.size(); ++i) r.sweep_axis.values.push_back(static_cast<double>(i));
  if (lights.size() != r.sweep_axis.values.size())
    jf::fail(axis_path, "image count mismatch: " + std::to_string(r.sweep_axis.values.size()) + " " + values_noun +
                            " but " + std::to_string(lights.size()) + " lights (" + why + ")");
  if (lights.size() < 2) jf::fail("lights", why + ": at least 2 lights are needed (one light is not a sampling axis)");
}

}  // namespace

bool covers_full_turn(const std::vector<double>& values) {
  if (values.size() < 2) return false;
  const double step = values[1] - values[0];
  for (size_t i = 1; i < values.size(); ++i)
    if (std::fabs(values[i] - values[i - 1] - step) > 1e-9) return false;
  return std::fabs(std::fabs(step * static_cast<double>(values.size())) - 360.0) < 1e-9;
}

RigSpec parse_rig(const json& j) {
  struct RigType {
    const char* name;
    RigKind kind;
    void (*parse)(const json&, RigSpec&);
  };
  static const RigType kTypes[] = {{"turntable", RigKind::Turntable, parse_turntable_rig},
                                   {"turntable-lights", RigKind::TurntableLights, parse_turntable_lights_rig},
                                   {"light-sweep", RigKind::LightSweep, parse_light_sweep_rig},
                                   {"explicit", RigKind::Explicit, parse_explicit_rig},
                                   {"dome", RigKind::Dome, parse_dome_rig},
                                   {"texel-grid", RigKind::TexelGrid, parse_texel_grid_rig}};
  std::vector<std::string> names;
  for (const RigType& t : kTypes) names.push_back(t.name);
  const std::string type = jf::choice(j, "type", "rig", "rig type", names);
  RigSpec r;
  for (const RigType& t : kTypes)
    if (type == t.name) {
      r.kind = t.kind;
      t.parse(j, r);
    }
  return r;
}

void check_rig_lights(RigSpec& r, const std::vector<LightSpec>& lights) {
  switch (r.kind) {
    case RigKind::TexelGrid:
      // The grid sets the light direction; only the intensity is used.
      require_light_count(lights, 1, "a texel-grid rig takes exactly one light (its intensity is used)");
      return;
    case RigKind::Dome:
      require_light_count(lights, 1,
                          "a dome rig takes exactly one light: every lamp has its intensity and falloff (its "
                          "position and frame are not used: the dome places the lamps)");
      return;
    case RigKind::LightSweep:
      check_one_light_per_axis_value(r, lights, "rig.axis.values", "sweep positions",
                                     "a light-sweep takes one light per image");
      return;
    case RigKind::TurntableLights:
      check_one_light_per_axis_value(r, lights, "rig.light_axis.values", "light_axis values",
                                     "a turntable-lights rig fires each light alone at every step");
      // The object turns, the lamps stay: camera-frame lights are the ones
      // fixed in the lab (an object-frame light would turn with the object).
      for (size_t i = 0; i < lights.size(); ++i)
        if (lights[i].frame != LightFrameSpec::Camera)
          jf::fail(jf::index("lights", i) + ".frame",
                   "the lamps of a turntable-lights rig are fixed in the lab: use frame 'camera' (an object-frame "
                   "light turns with the object)");
      return;
    case RigKind::Explicit:
      if (r.shots.size() != r.sweep_axis.values.size())
        jf::fail("rig.axis.values", "image count mismatch: " + std::to_string(r.sweep_axis.values.size()) +
                                        " axis values but " + std::to_string(r.shots.size()) + " shots");
      for (size_t i = 0; i < r.shots.size(); ++i)
        for (int li : r.shots[i].lights)
          if (static_cast<size_t>(li) >= lights.size())
            jf::fail(jf::index("rig.shots", i) + ".lights",
                     "light " + std::to_string(li) + " does not exist (" + std::to_string(lights.size()) + " lights)");
      return;
    case RigKind::Turntable:
      if (lights.empty()) jf::fail("lights", "at least one light is required");
      return;
  }
}

}  // namespace wtex::sim
