// Bad input: non-zero exit, a message naming the file and the field, and no
// session folder (nor a temporary one) left behind.
#include <gtest/gtest.h>

#include "tests/simulate/sim_test_util.h"

namespace wtex::sim {
namespace {
namespace fs = std::filesystem;

// Runs the tool on `scene` and checks the failure contract.
void expect_clean_failure(const test::ScratchDir& dir, const nlohmann::json& scene, const std::string& name,
                          const std::vector<std::string>& must_contain) {
  const fs::path scene_file = test::write_scene(dir.path(), name, scene);
  const fs::path out = dir / "out_session";
  const auto r = test::run_simulator(scene_file.string() + " -o " + out.string() + " --quiet");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(scene_file.string()), std::string::npos) << "message does not name the file: " << r.output;
  for (const auto& s : must_contain) EXPECT_NE(r.output.find(s), std::string::npos) << "missing '" << s << "' in: " << r.output;
  EXPECT_FALSE(fs::exists(out));
  for (const auto& entry : fs::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().filename().string().find(".out_session"), std::string::npos)
        << "temporary folder left behind: " << entry.path();
}

// A one-triangle glTF whose second vertex is NaN (buffer built by hand).
std::string nan_triangle_gltf() {
  float pos[9] = {0, 0, 0, std::nanf(""), 0, 0, 0, 1, 0};
  const auto* bytes = reinterpret_cast<const unsigned char*>(pos);
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string b64;
  for (size_t i = 0; i < sizeof pos; i += 3) {
    const unsigned v = bytes[i] << 16 | (i + 1 < sizeof pos ? bytes[i + 1] << 8 : 0) | (i + 2 < sizeof pos ? bytes[i + 2] : 0);
    b64 += k[(v >> 18) & 63];
    b64 += k[(v >> 12) & 63];
    b64 += i + 1 < sizeof pos ? k[(v >> 6) & 63] : '=';
    b64 += i + 2 < sizeof pos ? k[v & 63] : '=';
  }
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,)" + b64 + R"("}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}]})";
}

TEST(BadInput, UnknownMaterial) {
  test::ScratchDir dir;
  nlohmann::json j = test::small_sphere_scene();
  j["material"]["specular"] = {{"model", "phongg"}};
  expect_clean_failure(dir, j, "fish.json",
                       {"material.specular.model: unknown model 'phongg' (expected one of: none, torrance-sparrow, "
                        "torrance-sparrow-full, ward)"});
}

TEST(BadInput, MissingMesh) {
  test::ScratchDir dir;
  nlohmann::json j = test::small_sphere_scene();
  j["mesh"] = {{"gltf", "no_such_mesh.gltf"}};
  expect_clean_failure(dir, j, "missing.json", {"mesh.gltf", "no_such_mesh.gltf", "no such file"});
}

TEST(BadInput, MeshWithNanVertices) {
  test::ScratchDir dir;
  std::ofstream(dir / "nan.gltf") << nan_triangle_gltf();
  nlohmann::json j = test::small_sphere_scene();
  j["mesh"] = {{"gltf", "nan.gltf"}};
  expect_clean_failure(dir, j, "nan_scene.json", {"mesh.gltf", "nan.gltf"});
}

TEST(BadInput, ImageCountMismatch) {
  test::ScratchDir dir;
  nlohmann::json j = test::small_sphere_scene();
  j["rig"] = nlohmann::json::parse(R"({"type": "light-sweep", "view": {"eye": [0, 0, 4]},
      "axis": {"name": "light_deg", "values": [0, 10, 20]}})");
  j["lights"].push_back({{"position", {1, 0, 4}}});
  expect_clean_failure(dir, j, "count.json", {"rig.axis.values: image count mismatch: 3 sweep positions but 2 lights"});
}

TEST(BadInput, MalformedJsonValue) {
  test::ScratchDir dir;
  nlohmann::json j = test::small_sphere_scene();
  j["camera"]["height"] = "480";
  expect_clean_failure(dir, j, "value.json", {"camera.height: expected an integer, got string"});
}

TEST(BadInput, SyntaxErrorInJson) {
  test::ScratchDir dir;
  const fs::path scene_file = dir / "broken.json";
  std::ofstream(scene_file) << "{\"schema\": {\"name\": \"wavetex-scene\", \"version\": 1},";
  const auto r = test::run_simulator(scene_file.string() + " -o " + (dir / "out").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("broken.json: not valid JSON"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(BadInput, TextureAlbedoOnAPrimitive) {
  test::ScratchDir dir;
  nlohmann::json j = test::small_sphere_scene();
  j["material"]["albedo"] = {{"source", "texture"}};
  expect_clean_failure(dir, j, "tex.json", {"material.albedo.source: 'texture'", "no base-colour texture"});
}

TEST(BadInput, HelpWorks) {
  const auto r = test::run_simulator("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("--seed"), std::string::npos);
  EXPECT_NE(r.output.find("--threads"), std::string::npos);
  EXPECT_NE(r.output.find("--quiet"), std::string::npos);
}

}  // namespace
}  // namespace wtex::sim
