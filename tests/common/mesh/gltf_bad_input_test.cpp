// Crafted glTF files: each defect must give an error naming the file, and
// valid small files must load with the transforms applied.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "common/mesh/gltf_io.h"
#include "tests/common/image/scratch_dir.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// One triangle: positions (float VEC3) then uint16 indices, in an external
// .bin file next to the .gltf.
struct Triangle {
  float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  uint16_t indices[3] = {0, 1, 2};
  json gltf;
};

json triangle_json(const std::string& bin_uri, size_t bin_size) {
  return json{
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}, {"mode", 4}}}}}}},
      {"buffers", {{{"uri", bin_uri}, {"byteLength", bin_size}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
        {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 6}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"},
         {"min", {0, 0, 0}}, {"max", {1, 1, 0}}},
        {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}}}};
}

void write_bin(const fs::path& path, const Triangle& t) {
  std::string bytes(44, '\0');
  std::memcpy(bytes.data(), t.positions, 36);
  std::memcpy(bytes.data() + 36, t.indices, 6);
  std::ofstream(path, std::ios::binary) << bytes;
}

// Writes tri.bin and tri.gltf into `dir` (after `edit` changes the JSON) and
// returns the .gltf path.
template <typename Edit>
fs::path write_triangle(const fs::path& dir, const Triangle& t, Edit edit) {
  write_bin(dir / "tri.bin", t);
  json j = triangle_json("tri.bin", 44);
  edit(j);
  std::ofstream(dir / "tri.gltf") << j.dump();
  return dir / "tri.gltf";
}

fs::path write_triangle(const fs::path& dir, const Triangle& t) {
  return write_triangle(dir, t, [](json&) {});
}

void expect_error(const fs::path& path, wtex::ErrorCode code, const std::string& fragment) {
  auto mesh = wtex::load_gltf(path);
  ASSERT_FALSE(mesh.ok()) << "loaded but should fail: " << path;
  EXPECT_EQ(mesh.error().code(), code) << mesh.error().message();
  EXPECT_NE(mesh.error().message().find(path.filename().string()), std::string::npos)
      << "error does not name the file: " << mesh.error().message();
  EXPECT_NE(mesh.error().message().find(fragment), std::string::npos)
      << "expected '" << fragment << "' in: " << mesh.error().message();
}

TEST(GltfBadInput, ValidTriangleLoadsWithComputedNormal) {
  const fs::path dir = wtex_test::scratch_dir();
  auto mesh = wtex::load_gltf(write_triangle(dir, Triangle{}));
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  EXPECT_EQ(mesh->triangle_count(), 1u);
  EXPECT_FALSE(mesh->has_texcoords());
  // Counter-clockwise in the xy plane: the computed normal is +z.
  for (const glm::vec3& n : mesh->normals) EXPECT_LT(glm::length(n - glm::vec3(0, 0, 1)), 1e-6f);
}

TEST(GltfBadInput, NodeHierarchyTransformsAreApplied) {
  const fs::path dir = wtex_test::scratch_dir();
  // Root: translate (10, 0, 0); child: rotate +90 deg about x, scale 2.
  const double s = std::sqrt(0.5);
  auto path = write_triangle(dir, Triangle{}, [s](json& j) {
    j["scenes"] = {{{"nodes", {0}}}};
    j["nodes"] = {{{"translation", {10, 0, 0}}, {"children", {1}}},
                  {{"mesh", 0}, {"rotation", {s, 0, 0, s}}, {"scale", {2, 2, 2}}}};
  });
  auto mesh = wtex::load_gltf(path);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  // (0,1,0) -> scaled (0,2,0) -> rotated about x by +90: (0,0,2) -> +10 x.
  EXPECT_LT(glm::length(mesh->positions[2] - glm::vec3(10, 0, 2)), 1e-5f);
  EXPECT_LT(glm::length(mesh->positions[1] - glm::vec3(12, 0, 0)), 1e-5f);
  // The +z normal rotates to -y.
  EXPECT_LT(glm::length(mesh->normals[0] - glm::vec3(0, -1, 0)), 1e-5f);
}

TEST(GltfBadInput, MirrorTransformKeepsFrontFacesOutward) {
  const fs::path dir = wtex_test::scratch_dir();
  auto path = write_triangle(dir, Triangle{}, [](json& j) {
    j["nodes"] = {{{"mesh", 0}, {"scale", {-1, 1, 1}}}};
  });
  auto mesh = wtex::load_gltf(path);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  // Mirrored in x, the winding is flipped back so the normal stays +z.
  EXPECT_LT(glm::length(mesh->normals[0] - glm::vec3(0, 0, 1)), 1e-6f);
  const glm::vec3 e1 = mesh->positions[mesh->indices[1]] - mesh->positions[mesh->indices[0]];
  const glm::vec3 e2 = mesh->positions[mesh->indices[2]] - mesh->positions[mesh->indices[0]];
  EXPECT_GT(glm::cross(e1, e2).z, 0.0f);
}

// The same triangle as a binary .glb: JSON chunk + BIN chunk, no external files.
TEST(GltfBadInput, BinaryGlbLoads) {
  const fs::path dir = wtex_test::scratch_dir();
  Triangle t;
  std::string bin(44, '\0');
  std::memcpy(bin.data(), t.positions, 36);
  std::memcpy(bin.data() + 36, t.indices, 6);
  json j = triangle_json("", 44);
  j["buffers"] = {{{"byteLength", 44}}};
  std::string text = j.dump();
  while (text.size() % 4) text += ' ';  // chunks are 4-byte aligned
  auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  const uint32_t total = static_cast<uint32_t>(12 + 8 + text.size() + 8 + bin.size());
  const std::string glb = "glTF" + u32(2) + u32(total) + u32(static_cast<uint32_t>(text.size())) + "JSON" +
                          text + u32(static_cast<uint32_t>(bin.size())) + std::string("BIN\0", 4) + bin;
  std::ofstream(dir / "tri.glb", std::ios::binary) << glb;
  auto mesh = wtex::load_gltf(dir / "tri.glb");
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  EXPECT_EQ(mesh->triangle_count(), 1u);
  EXPECT_EQ(mesh->positions[1], glm::vec3(1, 0, 0));
}

TEST(GltfBadInput, MissingFile) {
  const fs::path dir = wtex_test::scratch_dir();
  expect_error(dir / "nothing_here.gltf", wtex::ErrorCode::NotFound, "no such file");
}

TEST(GltfBadInput, MalformedJson) {
  const fs::path dir = wtex_test::scratch_dir();
  std::ofstream(dir / "broken.gltf") << "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [";
  expect_error(dir / "broken.gltf", wtex::ErrorCode::InvalidData, "not a valid glTF");
}

TEST(GltfBadInput, IndexOutOfRange) {
  const fs::path dir = wtex_test::scratch_dir();
  Triangle t;
  t.indices[2] = 7;
  expect_error(write_triangle(dir, t), wtex::ErrorCode::OutOfBounds, "index 2 = 7 is out of range");
}

TEST(GltfBadInput, NaNVertex) {
  const fs::path dir = wtex_test::scratch_dir();
  Triangle t;
  t.positions[4] = std::numeric_limits<float>::quiet_NaN();  // vertex 1, y
  expect_error(write_triangle(dir, t), wtex::ErrorCode::InvalidData, "vertex 1 has a NaN");
}

TEST(GltfBadInput, InfiniteVertex) {
  const fs::path dir = wtex_test::scratch_dir();
  Triangle t;
  t.positions[6] = std::numeric_limits<float>::infinity();
  expect_error(write_triangle(dir, t), wtex::ErrorCode::InvalidData, "vertex 2 has a NaN or infinite");
}

TEST(GltfBadInput, UnknownRequiredExtension) {
  const fs::path dir = wtex_test::scratch_dir();
  auto path = write_triangle(dir, Triangle{}, [](json& j) {
    j["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    j["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  });
  expect_error(path, wtex::ErrorCode::Unsupported, "KHR_draco_mesh_compression");
}

TEST(GltfBadInput, UriEscapingTheAssetFolder) {
  const fs::path root = wtex_test::scratch_dir();
  fs::create_directories(root / "asset");
  write_bin(root / "outside.bin", Triangle{});  // exists, but outside
  Triangle t;
  auto path = write_triangle(root / "asset", t, [](json& j) { j["buffers"][0]["uri"] = "../outside.bin"; });
  expect_error(path, wtex::ErrorCode::InvalidData, "outside the asset folder");
}

TEST(GltfBadInput, AbsoluteUriOutsideTheAssetFolder) {
  // tinygltf joins every URI onto the asset folder (and "."), so an absolute
  // URI is looked up *inside* the folder and never reaches the real file.
  const fs::path root = wtex_test::scratch_dir();
  fs::create_directories(root / "asset");
  write_bin(root / "outside.bin", Triangle{});
  const std::string abs = (root / "outside.bin").string();
  auto path = write_triangle(root / "asset", Triangle{}, [&](json& j) { j["buffers"][0]["uri"] = abs; });
  expect_error(path, wtex::ErrorCode::NotFound, "outside.bin' does not exist");
}

TEST(GltfBadInput, MissingExternalBuffer) {
  const fs::path dir = wtex_test::scratch_dir();
  auto path = write_triangle(dir, Triangle{}, [](json& j) { j["buffers"][0]["uri"] = "gone.bin"; });
  expect_error(path, wtex::ErrorCode::NotFound, "gone.bin");
}

TEST(GltfBadInput, AccessorOverrunsItsBufferView) {
  const fs::path dir = wtex_test::scratch_dir();
  auto path = write_triangle(dir, Triangle{}, [](json& j) { j["accessors"][0]["count"] = 4; });
  auto mesh = wtex::load_gltf(path);
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message().find("tri.gltf"), std::string::npos) << mesh.error().message();
}

TEST(GltfBadInput, NonTriangleModeIsRejected) {
  const fs::path dir = wtex_test::scratch_dir();
  auto path = write_triangle(dir, Triangle{}, [](json& j) { j["meshes"][0]["primitives"][0]["mode"] = 1; });
  expect_error(path, wtex::ErrorCode::Unsupported, "only TRIANGLES");
}

TEST(GltfBadInput, SceneWithoutMeshesIsEmpty) {
  const fs::path dir = wtex_test::scratch_dir();
  auto path = write_triangle(dir, Triangle{}, [](json& j) { j["nodes"] = {{{"name", "empty"}}}; });
  expect_error(path, wtex::ErrorCode::InvalidData, "no triangles");
}

TEST(GltfBadInput, NodeCycleIsRejected) {
  const fs::path dir = wtex_test::scratch_dir();
  auto path = write_triangle(dir, Triangle{}, [](json& j) {
    j["nodes"] = {{{"mesh", 0}, {"children", {1}}}, {{"children", {0}}}};
  });
  auto mesh = wtex::load_gltf(path);
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message().find("tri.gltf"), std::string::npos) << mesh.error().message();
}

TEST(GltfBadInput, FileAboveTheSizeCap) {
  const fs::path dir = wtex_test::scratch_dir();
  auto path = write_triangle(dir, Triangle{});
  wtex::GltfLoadOptions opts;
  opts.max_file_bytes = 16;
  auto mesh = wtex::load_gltf(path, opts);
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message().find("tri.gltf"), std::string::npos) << mesh.error().message();
}

}  // namespace
