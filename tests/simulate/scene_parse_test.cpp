#include "simulate/scene_parse.h"

#include <gtest/gtest.h>

#include "tests/simulate/sim_test_util.h"

namespace wtex::sim {
namespace {
using nlohmann::json;

std::string parse_error(const json& j, const std::string& file = "scene.json") {
  auto r = parse_scene_json(j, file);
  return r.ok() ? std::string("(parsed fine)") : r.error().message();
}

TEST(SceneParse, SmallSceneParsesWithDefaults) {
  auto r = parse_scene_json(test::small_sphere_scene(), "/x/scene.json");
  ASSERT_TRUE(r.ok()) << r.error().message();
  const Scene& s = r.value();
  EXPECT_EQ(s.mesh->kind, MeshKind::Sphere);
  EXPECT_EQ(s.rig.kind, RigKind::Turntable);
  EXPECT_EQ(s.rig.turntable.steps, 3);
  EXPECT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].falloff, Falloff::None);
  EXPECT_EQ(s.material.specular.model, SpecularModel::None);
  EXPECT_FALSE(s.effects.shadows);
  EXPECT_FALSE(s.effects.noise.has_value());
}

TEST(SceneParse, GltfPathIsRelativeToTheSceneFile) {
  json j = test::small_sphere_scene();
  j["mesh"] = {{"gltf", "../meshes/Duck.gltf"}};
  auto r = parse_scene_json(j, "/a/scenes/fish.json");
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r.value().mesh->gltf, std::filesystem::path("/a/meshes/Duck.gltf"));
}

TEST(SceneParse, UnknownSpecularModelNamesFileFieldAndChoices) {
  json j = test::small_sphere_scene();
  j["material"]["specular"] = {{"model", "phongg"}};
  EXPECT_EQ(parse_error(j, "fish.json"),
            "InvalidArgument: fish.json: material.specular.model: unknown model 'phongg' (expected one of: none, "
            "torrance-sparrow, torrance-sparrow-full, ward)");
}

TEST(SceneParse, UnknownDiffuseModelAndUnknownKeys) {
  json j = test::small_sphere_scene();
  j["material"]["diffuse"]["model"] = "minnaert";
  EXPECT_NE(parse_error(j).find("material.diffuse.model: unknown model 'minnaert'"), std::string::npos);
  j = test::small_sphere_scene();
  j["camera"]["fov"] = 30;
  EXPECT_NE(parse_error(j).find("camera.fov: unknown field 'fov'"), std::string::npos);
  j = test::small_sphere_scene();
  j["effects"] = {{"bloom", true}};
  EXPECT_NE(parse_error(j).find("effects.bloom: unknown effect 'bloom'"), std::string::npos);
}

TEST(SceneParse, MalformedValuesNameTheField) {
  json j = test::small_sphere_scene();
  j["camera"]["width"] = "640";
  EXPECT_NE(parse_error(j).find("scene.json: camera.width: expected an integer, got string"), std::string::npos);
  j = test::small_sphere_scene();
  j["lights"][0]["intensity"] = {1, 1};
  EXPECT_NE(parse_error(j).find("lights[0].intensity: expected an array of 3 numbers"), std::string::npos);
  j = test::small_sphere_scene();
  j["material"]["specular"] = {{"model", "torrance-sparrow"}, {"ks", {0.1, 0.1, 0.1}}, {"sigma", -1}};
  EXPECT_NE(parse_error(j).find("material.specular.sigma: value -1 out of range"), std::string::npos);
  j = test::small_sphere_scene();
  j["rig"]["steps"] = 2.5;
  EXPECT_NE(parse_error(j).find("rig.steps: expected an integer, got 2.5"), std::string::npos);
}

TEST(SceneParse, SchemaVersionIsChecked) {
  json j = test::small_sphere_scene();
  j["schema"]["version"] = 2;
  EXPECT_NE(parse_error(j).find("schema.version: unsupported version 2"), std::string::npos);
}

TEST(SceneParse, LightSweepNeedsOneLightPerImage) {
  json j = test::small_sphere_scene();
  j["rig"] = json::parse(R"({"type": "light-sweep", "view": {"eye": [0, 0, 4]},
                             "axis": {"name": "light_deg", "values": [0, 10, 20]}})");
  EXPECT_NE(parse_error(j).find("rig.axis.values: image count mismatch: 3 sweep positions but 1 lights"),
            std::string::npos);
}

TEST(SceneParse, ExplicitRigChecksShotCountAndLightIndices) {
  json j = test::small_sphere_scene();
  j["rig"] = json::parse(R"({"type": "explicit", "axis": {"name": "shot", "values": [0, 1, 2]},
                             "shots": [{"view": {"eye": [0, 0, 4]}, "lights": [0]},
                                       {"view": {"eye": [4, 0, 0]}, "lights": [0]}]})");
  EXPECT_NE(parse_error(j).find("rig.axis.values: image count mismatch: 3 axis values but 2 shots"), std::string::npos);
  j["rig"]["axis"]["values"] = {0, 1};
  j["rig"]["shots"][1]["lights"] = {0, 3};
  EXPECT_NE(parse_error(j).find("rig.shots[1].lights: light 3 does not exist (1 lights)"), std::string::npos);
  j["rig"]["shots"][1]["lights"] = {0};
  j["rig"]["shots"][1]["view"]["eye"] = {0, 0, 0};
  EXPECT_NE(parse_error(j).find("rig.shots[1].view.target: equals view.eye"), std::string::npos);
}

TEST(SceneParse, EffectsAreOffUnlessListed) {
  json j = test::small_sphere_scene();
  j["effects"] = json::parse(R"({"shadows": true, "interreflection": {"samples": 4}, "noise": {},
                                 "polarizer_leakage": {"extinction_ratio": 0.02}, "pose_jitter": false})");
  auto r = parse_scene_json(j, "s.json");
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_TRUE(r.value().effects.shadows);
  EXPECT_EQ(r.value().effects.interreflection->samples, 4);
  EXPECT_TRUE(r.value().effects.noise.has_value());
  EXPECT_DOUBLE_EQ(*r.value().effects.extinction_ratio, 0.02);
  EXPECT_FALSE(r.value().effects.pose_jitter.has_value());
  EXPECT_FALSE(r.value().effects.exposure.has_value());
}

TEST(SceneParse, QuantizedOutputCannotClipAboveFullScale) {
  json j = test::small_sphere_scene();
  j["effects"] = json::parse(R"({"exposure": {"bit_depth": 8, "saturation": 2.0}})");
  EXPECT_NE(parse_error(j).find("effects.exposure.saturation: must be <= 1"), std::string::npos);
}

}  // namespace
}  // namespace wtex::sim
