// The multi-axis image rigs (docs/scene.md, "rig"): turntable-lights (turntable
// × lamps fixed in the lab) and dome (lamps on a hemisphere, optionally on a
// turntable). Their scene fields, the sessions they write (axes in order,
// periodic flags, one index per axis), that every lamp gives its own image,
// that a view's primary rays are traced once for all its lamps, and
// determinism.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "common/session/session_io.h"
#include "simulate/scene_parse.h"
#include "tests/simulate/sim_test_util.h"

namespace wtex::sim {
namespace {
using nlohmann::json;

std::string parse_error(const json& j) {
  auto r = parse_scene_json(j, "rigs.json");
  return r.ok() ? std::string("(parsed fine)") : r.error().message();
}

// 3 steps of 120° × 3 lamps fixed beside the camera.
json turntable_lights_scene() {
  json j = test::small_sphere_scene();
  j["rig"] = json::parse(R"({"type": "turntable-lights", "view": {"eye": [0, 0.5, 4], "target": [0, 0, 0]},
                             "steps": 3, "step_deg": 120})");
  j["lights"] = json::parse(R"([{"position": [-2, -1, 0], "frame": "camera"},
                                {"position": [0, -2, 0], "frame": "camera"},
                                {"position": [2, -1, 0], "frame": "camera"}])");
  return j;
}

// 4 azimuths × 2 zeniths about the sphere, radius 5.
json dome_scene() {
  json j = test::small_sphere_scene();
  j["rig"] = json::parse(R"({"type": "dome", "view": {"eye": [0, 0.5, 4], "target": [0, 0, 0]},
                             "light_azimuth": {"start": 0, "step": 90, "count": 4},
                             "light_zenith": {"values": [30, 60]}, "radius": 5})");
  return j;
}

// Simulates `j` and loads the session it wrote.
Session simulate_and_load(const test::ScratchDir& dir, const json& j, SimulateStats& stats) {
  test::simulate_ok(test::write_scene(dir.path(), "rig.json", j), dir / "s", stats);
  auto s = load_session(dir / "s");
  EXPECT_TRUE(s.ok()) << s.error().message();
  return s.ok() ? s.value() : Session{};
}

// Mean absolute difference of two images of the session.
double image_difference(const Session& s, size_t a, size_t b) {
  auto ia = load_session_image(s, a);
  auto ib = load_session_image(s, b);
  EXPECT_TRUE(ia.ok() && ib.ok());
  if (!ia.ok() || !ib.ok()) return 0;
  double sum = 0;
  for (size_t i = 0; i < ia->data.size(); ++i) sum += std::fabs(ia->data[i] - ib->data[i]);
  return sum / static_cast<double>(ia->data.size());
}

TEST(TurntableLightsRig, ParsesWithADefaultLightIndexAxis) {
  auto r = parse_scene_json(turntable_lights_scene(), "rigs.json");
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->rig.kind, RigKind::TurntableLights);
  EXPECT_EQ(r->rig.turntable.steps, 3);
  EXPECT_EQ(r->rig.sweep_axis.name, "light_index");
  EXPECT_EQ(r->rig.sweep_axis.values, (std::vector<double>{0, 1, 2}));
  EXPECT_FALSE(r->rig.sweep_axis.periodic);
}

TEST(TurntableLightsRig, BadFieldsAreNamed) {
  json j = turntable_lights_scene();
  j["rig"]["light_axis"] = {{"name", "light_azimuth"}, {"values", {0, 90}}};
  EXPECT_NE(parse_error(j).find("rigs.json: rig.light_axis.values: image count mismatch: 2 light_axis values but 3 "
                                "lights (a turntable-lights rig fires each light alone at every step)"),
            std::string::npos)
      << parse_error(j);
  j = turntable_lights_scene();
  j["lights"][1]["frame"] = "object";
  EXPECT_NE(parse_error(j).find("lights[1].frame: the lamps of a turntable-lights rig are fixed in the lab"),
            std::string::npos)
      << parse_error(j);
  j = turntable_lights_scene();
  j["lights"].erase(1);
  j["lights"].erase(1);
  EXPECT_NE(parse_error(j).find("lights: a turntable-lights rig fires each light alone at every step: at least 2 lights"),
            std::string::npos)
      << parse_error(j);
  j = turntable_lights_scene();
  j["rig"]["steps"] = 1;
  EXPECT_NE(parse_error(j).find("rig.steps: a turntable needs at least 2 steps"), std::string::npos) << parse_error(j);
  j = turntable_lights_scene();
  j["rig"]["lamps"] = 3;
  EXPECT_NE(parse_error(j).find("rig.lamps: unknown field 'lamps'"), std::string::npos) << parse_error(j);
}

TEST(TurntableLightsRig, SessionHasTurntableThenLampAxesAndOneImagePerLamp) {
  test::ScratchDir dir;
  json j = turntable_lights_scene();
  j["rig"]["light_axis"] = json::parse(R"({"name": "light_azimuth", "values": [-60, 0, 60], "unit": "deg"})");
  SimulateStats stats;
  const Session s = simulate_and_load(dir, j, stats);
  ASSERT_EQ(s.axes.size(), 2u);
  EXPECT_EQ(s.axes[0].name, "turntable_deg");
  EXPECT_TRUE(s.axes[0].periodic);  // 3 × 120° is one turn
  EXPECT_EQ(s.axes[1].name, "light_azimuth");
  EXPECT_EQ(s.axes[1].values, (std::vector<double>{-60, 0, 60}));
  EXPECT_FALSE(s.axes[1].periodic);
  ASSERT_EQ(s.images.size(), 3u * 3u * 2u);
  ASSERT_TRUE(s.camera && s.camera->turntable);
  for (size_t i = 0; i < s.images.size(); ++i) {
    const int view = static_cast<int>(i / 6), lamp = static_cast<int>(i / 2 % 3);
    EXPECT_EQ(s.images[i].indices, (std::vector<int>{view, lamp})) << i;
    EXPECT_EQ(s.images[i].view, view) << i;
    EXPECT_EQ(s.images[i].lights, (std::vector<int>{lamp})) << i;
  }
  for (const PointLight& l : s.lights) EXPECT_EQ(l.frame, LightFrame::Camera);
  // Each lamp lights the sphere differently; the parallel polarizer images
  // of view 1 under lamps 0, 1, 2 are images 6, 8, 10.
  EXPECT_GT(image_difference(s, 6, 8), 1e-3);
  EXPECT_GT(image_difference(s, 8, 10), 1e-3);
  // Primary rays once per view, shared by its 3 lamps and 2 polarizer images.
  EXPECT_EQ(stats.primary_rays, 3u * 48u * 32u);
}

TEST(TurntableLightsRig, SameSeedGivesIdenticalBytesAcrossThreadCounts) {
  test::ScratchDir dir;
  json j = turntable_lights_scene();
  j["rig"]["steps"] = 2;
  j["rig"]["step_deg"] = 180;
  j["effects"] = json::parse(R"({"noise": {"gain": 0.001, "read_sigma": 0.01}, "shadows": true})");
  const auto scene_file = test::write_scene(dir.path(), "tl.json", j);
  SimulateStats a, b;
  test::simulate_ok(scene_file, dir / "a", a, 7, 1);
  test::simulate_ok(scene_file, dir / "b", b, 7, 2);
  auto s = load_session(dir / "a");
  ASSERT_TRUE(s.ok()) << s.error().message();
  ASSERT_EQ(s->images.size(), 12u);
  for (const auto& e : s->images)
    EXPECT_EQ(test::read_bytes(dir / "a" / e.file), test::read_bytes(dir / "b" / e.file)) << e.file;
  EXPECT_EQ(test::read_bytes(dir / "a" / "session.json"), test::read_bytes(dir / "b" / "session.json"));
}

TEST(DomeRig, AzimuthIsPeriodicOnlyWhenItMakesOneTurn) {
  auto r = parse_scene_json(dome_scene(), "rigs.json");
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->rig.kind, RigKind::Dome);
  EXPECT_TRUE(r->rig.dome.azimuth.periodic);
  EXPECT_FALSE(r->rig.dome.zenith.periodic);
  EXPECT_FALSE(r->rig.dome.turntable.has_value());
  json j = dome_scene();
  j["rig"]["light_azimuth"] = {{"values", {0, 45, 90}}};
  r = parse_scene_json(j, "rigs.json");
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_FALSE(r->rig.dome.azimuth.periodic);  // an arc, not a ring
}

TEST(DomeRig, BadFieldsAreNamed) {
  json j = dome_scene();
  j["rig"]["light_zenith"]["values"] = {0, 45};
  EXPECT_NE(parse_error(j).find("rig.light_zenith.values[0]: zenith 0 puts the lamp on the pole"), std::string::npos)
      << parse_error(j);
  j["rig"]["light_zenith"]["values"] = {45, 95};
  EXPECT_NE(parse_error(j).find("rig.light_zenith.values[1]: angle 95"), std::string::npos) << parse_error(j);
  j = dome_scene();
  j["rig"]["light_azimuth"]["periodic"] = true;
  EXPECT_NE(parse_error(j).find("rig.light_azimuth.periodic: unknown field 'periodic'"), std::string::npos)
      << parse_error(j);
  j = dome_scene();
  j["rig"]["light_zenith"] = {{"values", {45}}};
  EXPECT_NE(parse_error(j).find("rig.light_zenith.values: a sampling axis needs at least 2 values"), std::string::npos)
      << parse_error(j);
  j = dome_scene();
  j["rig"].erase("radius");
  EXPECT_NE(parse_error(j).find("rig.radius: required field is missing"), std::string::npos) << parse_error(j);
  j = dome_scene();
  j["lights"].push_back(j["lights"][0]);
  EXPECT_NE(parse_error(j).find("lights: a dome rig takes exactly one light"), std::string::npos) << parse_error(j);
  j = dome_scene();
  j["rig"]["turntable"] = {{"steps", 2}, {"step", 180}};
  EXPECT_NE(parse_error(j).find("rig.turntable.step: unknown field 'step'"), std::string::npos) << parse_error(j);
}

TEST(DomeRig, SessionHasAzimuthAndZenithAxesAndLampsOnTheHemisphere) {
  test::ScratchDir dir;
  SimulateStats stats;
  const Session s = simulate_and_load(dir, dome_scene(), stats);
  ASSERT_EQ(s.axes.size(), 2u);
  EXPECT_EQ(s.axes[0].name, "light_azimuth");
  EXPECT_EQ(s.axes[0].values, (std::vector<double>{0, 90, 180, 270}));
  EXPECT_TRUE(s.axes[0].periodic);
  EXPECT_EQ(s.axes[1].name, "light_zenith");
  EXPECT_FALSE(s.axes[1].periodic);
  ASSERT_EQ(s.lights.size(), 8u);
  ASSERT_EQ(s.images.size(), 16u);
  ASSERT_TRUE(s.camera);
  EXPECT_EQ(view_count(*s.camera), 1u);
  // Lamp a·2 + z sits at the radius from the centre, at zenith z from the
  // pole (+y, the view's up) and at azimuth a from the camera's side (+z).
  for (int a = 0; a < 4; ++a)
    for (int z = 0; z < 2; ++z) {
      const size_t lamp = static_cast<size_t>(a * 2 + z);
      auto p = light_position_object(s, lamp, 0);
      ASSERT_TRUE(p.ok());
      EXPECT_NEAR(glm::length(*p), 5.0, 1e-9);
      EXPECT_NEAR(std::acos(p->y / 5.0) * 180 / std::numbers::pi, s.axes[1].values[static_cast<size_t>(z)], 1e-6);
      EXPECT_NEAR(std::atan2(p->x, p->z) * 180 / std::numbers::pi,
                  std::remainder(s.axes[0].values[static_cast<size_t>(a)], 360.0), 1e-6);
      const ImageEntry& e = s.images[lamp * 2];
      EXPECT_EQ(e.indices, (std::vector<int>{a, z}));
      EXPECT_EQ(e.lights, (std::vector<int>{static_cast<int>(lamp)}));
    }
  // Azimuth 0 vs 90 at zenith 60 light different sides of the sphere.
  EXPECT_GT(image_difference(s, 2, 6), 1e-3);
  EXPECT_EQ(stats.primary_rays, 48u * 32u);  // one view, traced once for 8 lamps
}

TEST(DomeRig, OnATurntableTheTurntableIsTheFirstOfThreeAxes) {
  test::ScratchDir dir;
  json j = dome_scene();
  j["rig"]["light_azimuth"] = {{"values", {0, 120, 240}}};
  j["rig"]["turntable"] = {{"steps", 2}, {"step_deg", 90}};
  SimulateStats stats;
  const Session s = simulate_and_load(dir, j, stats);
  ASSERT_EQ(s.axes.size(), 3u);
  EXPECT_EQ(s.axes[0].name, "turntable_deg");
  EXPECT_FALSE(s.axes[0].periodic);  // 2 × 90° is half a turn
  EXPECT_EQ(s.axes[1].name, "light_azimuth");
  EXPECT_TRUE(s.axes[1].periodic);
  EXPECT_EQ(s.axes[2].name, "light_zenith");
  ASSERT_EQ(s.images.size(), 2u * 3u * 2u * 2u);
  EXPECT_EQ(s.images[12].indices, (std::vector<int>{1, 0, 0}));  // first image of view 1
  EXPECT_EQ(s.images[12].view, 1);
  // The lamps stay in the lab while the object turns 90° about +y through
  // the centre (the origin): in object coordinates lamp 3 turns by −90°.
  auto p0 = light_position_object(s, 3, 0), p1 = light_position_object(s, 3, 1);
  ASSERT_TRUE(p0.ok() && p1.ok());
  const glm::dvec3 turned(glm::rotate(glm::dmat4(1.0), -std::numbers::pi / 2, glm::dvec3(0, 1, 0)) *
                          glm::dvec4(*p0, 1.0));
  EXPECT_NEAR(glm::length(turned - *p1), 0.0, 1e-9);
  EXPECT_GT(glm::length(*p0 - *p1), 1.0);
  EXPECT_GT(image_difference(s, 0, 12), 1e-3);  // the checker turned
  EXPECT_EQ(stats.primary_rays, 2u * 48u * 32u);
}

}  // namespace
}  // namespace wtex::sim
