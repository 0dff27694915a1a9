// wtex-export end to end on the tiny_container fixture (a simulated sphere):
// the Khronos glTF-Validator passes its .glb and .gltf with 0 errors, tinygltf
// (through the project's validating glTF loader, and directly for the
// material) reads them back to what the container holds, and bad input
// fails with the file named and no output left behind.
#include <gtest/gtest.h>

#include <tiny_gltf.h>

#include <algorithm>
#include <fstream>

#include "common/container/container_reader.h"
#include "common/image/srgb.h"
#include "common/mesh/gltf_io.h"
#include "export/export_model.h"
#include "tests/support/program_runner.h"

namespace {

namespace fs = std::filesystem;
using wtex_test::program;

fs::path scratch() { return wtex_test::process_scratch("wtex_export_test"); }
const fs::path kContainer = WTEX_TINY_CONTAINER;

int run(const std::string& args, std::string* log) {
  return wtex_test::run_program(program("wtex-export").string() + " " + args, scratch(), log);
}

// 0 errors from the Khronos glTF-Validator (tools/gltf-validator).
void expect_valid(const fs::path& file) {
  std::string log;
  const int rc = wtex_test::run_program(std::string(WTEX_NODE) + " " + WTEX_GLTF_VALIDATOR + " " + file.string(),
                                        scratch(), &log);
  EXPECT_EQ(rc, 0) << log;
  EXPECT_NE(log.find(": 0 errors"), std::string::npos) << log;
}

// The material as tinygltf reads it (images are left encoded: the project's
// loader decodes the base colour).
tinygltf::Material load_material(const fs::path& file) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader([](tinygltf::Image*, int, std::string*, std::string*, int, int, const unsigned char*, int,
                           void*) { return true; },
                        nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = file.extension() == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, file.string())
                                             : loader.LoadASCIIFromFile(&model, &err, &warn, file.string());
  EXPECT_TRUE(ok) << err;
  EXPECT_EQ(model.materials.size(), 1u);
  return model.materials.empty() ? tinygltf::Material{} : model.materials[0];
}

// What the file holds against the container: one vertex per face corner, the
// base colour under each face's first corner texel equal to `expected` (8-bit
// sRGB), and the specular fit as exported.
void expect_matches(const fs::path& file, const wtex::ImageF& expected) {
  auto c = wtex::container::read_container(kContainer);
  ASSERT_TRUE(c.ok()) << c.error().message();
  const wtex::container::ContainerView& v = c->view();
  auto mesh = wtex::load_gltf(file);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  ASSERT_EQ(mesh->triangle_count(), v.mesh.face_count());
  ASSERT_EQ(mesh->vertex_count(), 3u * v.mesh.face_count());
  ASSERT_TRUE(mesh->base_color.has_value());
  const wtex::ImageF& tex = *mesh->base_color;
  ASSERT_EQ(tex.width, int(v.atlas.width));
  ASSERT_EQ(tex.height, int(v.atlas.height));
  for (uint32_t f = 0; f < v.mesh.face_count(); ++f) {
    const glm::vec2 uv = mesh->texcoords[mesh->indices[3 * f]];
    const int x = int(uv.x * tex.width), y = int(uv.y * tex.height);  // the corner texel's centre
    EXPECT_EQ(x, int(v.atlas.origins[f].x));
    EXPECT_EQ(y, int(v.atlas.origins[f].y));
    for (int ch = 0; ch < 3; ++ch)  // within one 8-bit sRGB code
      EXPECT_NEAR(wtex::linear_to_srgb(tex.at(x, y, ch)), wtex::linear_to_srgb(std::clamp(expected.at(x, y, ch), 0.f, 1.f)),
                  0.6 / 255.0)
          << "face " << f << " channel " << ch;
  }
  const wtex::exporter::PbrSpecular s = wtex::exporter::map_specular(wtex::decode::decode_lobe(*v.specular));
  ASSERT_TRUE(s.present);
  const tinygltf::Material m = load_material(file);
  EXPECT_NEAR(m.pbrMetallicRoughness.roughnessFactor, s.roughness, 1e-6);
  EXPECT_EQ(m.pbrMetallicRoughness.metallicFactor, 0.0);
  ASSERT_TRUE(m.extensions.count("KHR_materials_specular"));
  const tinygltf::Value& spec = m.extensions.at("KHR_materials_specular");
  EXPECT_NEAR(spec.Get("specularColorFactor").Get(0).GetNumberAsDouble(), s.specular_color[0], 1e-6);
}

wtex::ImageF albedo() {
  auto c = wtex::container::read_container(kContainer);
  auto a = wtex::exporter::albedo_image(c->view(), "tiny");
  EXPECT_TRUE(a.ok());
  return a.value();
}

TEST(ExportCli, GlbAndGltfPassTheValidatorAndReadBack) {
  for (const char* name : {"tiny.glb", "tiny.gltf"}) {
    const fs::path out = scratch() / name;
    std::string log;
    ASSERT_EQ(run(kContainer.string() + " -o " + out.string(), &log), 0) << log;
    expect_valid(out);
    expect_matches(out, albedo());
  }
}

TEST(ExportCli, ViewBakesTheResidualAndTexturesAreWritten) {
  const fs::path out = scratch() / "view3.glb", tex = scratch() / "textures";
  std::string log;
  ASSERT_EQ(run(kContainer.string() + " -o " + out.string() + " --view 3 --textures " + tex.string(), &log), 0) << log;
  expect_valid(out);
  auto c = wtex::container::read_container(kContainer);
  auto residual = wtex::exporter::residual_image(c->view(), 3, 1.0, "tiny");
  ASSERT_TRUE(residual.ok()) << residual.error().message();
  double energy = 0;
  for (float r : residual->data) energy += double(r) * r;
  EXPECT_GT(energy, 0.0) << "view 3 has a residual to bake";
  expect_matches(out, wtex::exporter::baked_base_color(albedo(), residual.value()));
  for (const char* f : {"albedo.png", "albedo.exr", "residual_view3.exr", "base_color_view3.png"})
    EXPECT_TRUE(fs::is_regular_file(tex / f)) << f;
}

// A failure names the file, exits non-zero and writes nothing.
void expect_refused(const std::string& args, const fs::path& out, const std::string& named) {
  std::string log;
  EXPECT_NE(run(args, &log), 0) << log;
  EXPECT_NE(log.find("wtex-export: "), std::string::npos) << log;
  EXPECT_NE(log.find(named), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out)) << out;
}

TEST(ExportCli, BadInputIsRefusedWithoutOutput) {
  const fs::path out = scratch() / "bad.glb";
  const fs::path missing = scratch() / "missing.wtex";
  expect_refused(missing.string() + " -o " + out.string(), out, missing.string());
  // A container cut in half.
  const fs::path cut = scratch() / "cut.wtex";
  {
    std::ifstream in(kContainer, std::ios::binary);
    std::string bytes(std::istreambuf_iterator<char>(in), {});
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  expect_refused(cut.string() + " -o " + out.string(), out, cut.string());
  expect_refused(kContainer.string() + " -o " + out.string() + " --view 99", out, "view 99");
  const fs::path obj = scratch() / "out.obj";
  expect_refused(kContainer.string() + " -o " + obj.string(), obj, ".glb or .gltf");
  const fs::path nowhere = scratch() / "no_such_folder" / "x.glb";
  expect_refused(kContainer.string() + " -o " + nowhere.string(), nowhere, "no_such_folder");
}

}  // namespace
