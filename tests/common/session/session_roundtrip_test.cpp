#include <gtest/gtest.h>

#include <cmath>

#include "common/image/png_io.h"
#include "common/session/session_io.h"
#include "tests/common/image/scratch_dir.h"
#include "tests/common/session/session_fixture.h"

namespace fs = std::filesystem;

namespace {

void expect_mat_near(const glm::dmat4& a, const glm::dmat4& b, double tol) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], tol) << "row " << r << " col " << c;
}

TEST(SessionRoundTrip, WriteThenLoadGivesTheSameSession) {
  const fs::path dir = wtex_test::scratch_dir() / "s";
  const wtex::Session s = wtex_test::turntable_session();
  wtex_test::write_fixture(s, dir);
  auto loaded = wtex::load_session(dir);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  EXPECT_EQ(loaded->dir, dir);
  // Every field, compared through the canonical JSON form.
  EXPECT_EQ(wtex::session_to_json(*loaded), wtex::session_to_json(s));
  EXPECT_EQ(loaded->images.size(), 8u);
  EXPECT_EQ(loaded->images[3].file, "view_01_pol090.exr");
  EXPECT_EQ(loaded->calibration["source"], "unit test");
  ASSERT_TRUE(loaded->camera->turntable.has_value());
  expect_mat_near(loaded->camera->turntable->base_pose, s.camera->turntable->base_pose, 0.0);
}

TEST(SessionRoundTrip, ImagesComeBackDividedByTheirExposure) {
  const fs::path dir = wtex_test::scratch_dir() / "s";
  const wtex::Session s = wtex_test::turntable_session();
  wtex_test::write_fixture(s, dir);
  auto loaded = wtex::load_session(dir);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  for (size_t i = 0; i < s.images.size(); ++i) {
    auto img = wtex::load_session_image(*loaded, i);
    ASSERT_TRUE(img.ok()) << img.error().message();
    const wtex::ImageF raw = wtex_test::test_image(static_cast<int>(i));
    const float scale = static_cast<float>(1.0 / s.images[i].exposure);
    ASSERT_EQ(img->data.size(), raw.data.size());
    for (size_t k = 0; k < raw.data.size(); ++k) ASSERT_EQ(img->data[k], raw.data[k] * scale);
  }
  auto mesh = wtex::load_session_mesh(*loaded);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  EXPECT_EQ(mesh->positions, wtex_test::tetrahedron().positions);
}

TEST(SessionRoundTrip, TurntableAndExplicitPosesAgree) {
  const wtex::Session table = wtex_test::turntable_session();
  wtex::Session explicit_form = table;
  explicit_form.camera->poses = wtex::all_view_poses(*table.camera);
  explicit_form.camera->turntable.reset();
  const fs::path root = wtex_test::scratch_dir();
  wtex_test::write_fixture(table, root / "table");
  wtex_test::write_fixture(explicit_form, root / "explicit");
  auto a = wtex::load_session(root / "table");
  auto b = wtex::load_session(root / "explicit");
  ASSERT_TRUE(a.ok()) << a.error().message();
  ASSERT_TRUE(b.ok()) << b.error().message();
  ASSERT_FALSE(b->camera->turntable.has_value());
  ASSERT_EQ(wtex::view_count(*a->camera), 4u);
  ASSERT_EQ(wtex::view_count(*b->camera), 4u);
  for (size_t v = 0; v < 4; ++v)
    expect_mat_near(wtex::view_pose(*a->camera, v).value(), wtex::view_pose(*b->camera, v).value(), 1e-15);
  EXPECT_FALSE(wtex::view_pose(*a->camera, 4).ok());
}

TEST(SessionPose, TurntableRotatesAboutTheCentreByTheRightHandRule) {
  wtex::Camera cam;
  cam.intrinsics = {100, 100, 50, 50, 100, 100};
  wtex::Turntable t;
  t.axis = {0, 2, 0};  // not unit: normalised
  t.centre = {1, 0, 0};
  t.base_pose = glm::dmat4(1.0);
  t.base_pose[3] = glm::dvec4(0, 0, 5, 1);
  t.angles_deg = {0, 90};
  cam.turntable = t;
  // At 0 deg the pose is the base pose.
  const glm::dvec4 p(2, 0, 0, 1);  // one unit from the centre along +x
  const glm::dvec4 at0 = wtex::view_pose(cam, 0).value() * p;
  EXPECT_NEAR(glm::length(glm::dvec3(at0) - glm::dvec3(2, 0, 5)), 0.0, 1e-12);
  // +90 deg about +y takes +x to -z: (1,0,0) + (0,0,-1), then +5 z.
  const glm::dvec4 at90 = wtex::view_pose(cam, 1).value() * p;
  EXPECT_NEAR(glm::length(glm::dvec3(at90) - glm::dvec3(1, 0, 4)), 0.0, 1e-12);
  // The centre itself never moves.
  const glm::dvec4 c = wtex::view_pose(cam, 1).value() * glm::dvec4(1, 0, 0, 1);
  EXPECT_NEAR(glm::length(glm::dvec3(c) - glm::dvec3(1, 0, 5)), 0.0, 1e-12);
}

TEST(SessionPose, LightPositionsConvertBetweenFrames) {
  wtex::Session s = wtex_test::turntable_session();
  s.lights.push_back({glm::dvec3(0.25, 0, 0.125), wtex::LightFrame::Object, glm::dvec3(1)});
  // Camera-frame light: fixed in camera space for every view.
  for (size_t v = 0; v < 4; ++v) {
    EXPECT_EQ(wtex::light_position_camera(s, 0, v).value(), s.lights[0].position);
    const glm::dvec3 obj = wtex::light_position_object(s, 0, v).value();
    const glm::dvec3 back = glm::dvec3(wtex::view_pose(*s.camera, v).value() * glm::dvec4(obj, 1));
    EXPECT_NEAR(glm::length(back - s.lights[0].position), 0.0, 1e-12);
  }
  // An object-frame light at the turntable centre maps to the same camera
  // point in every view (the centre does not move).
  const glm::dvec3 c0 = wtex::light_position_camera(s, 1, 0).value();
  const glm::dvec3 c2 = wtex::light_position_camera(s, 1, 2).value();
  EXPECT_NEAR(glm::length(c0 - c2), 0.0, 1e-12);
  EXPECT_FALSE(wtex::light_position_camera(s, 5, 0).ok());
}

TEST(SessionRoundTrip, PngImagesDecodeWithTheirTransferFunction) {
  wtex::Session s = wtex_test::turntable_session();
  for (size_t i = 0; i < s.images.size(); ++i) {
    auto& e = s.images[i];
    e.file = "img_" + std::to_string(i) + ".png";
    e.format = wtex::ImageFileFormat::Png;
    e.transfer = i % 2 ? wtex::TransferFunction::Srgb : wtex::TransferFunction::Linear;
    e.bit_depth = i % 4 < 2 ? 16 : 8;
  }
  const fs::path dir = wtex_test::scratch_dir() / "png";
  wtex_test::write_fixture(s, dir);
  auto loaded = wtex::load_session(dir);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  EXPECT_EQ(wtex::session_to_json(*loaded), wtex::session_to_json(s));
  for (size_t i = 0; i < s.images.size(); ++i) {
    auto img = wtex::load_session_image(*loaded, i);
    ASSERT_TRUE(img.ok()) << img.error().message();
    // Reference: the same file decoded directly, then divided by exposure.
    auto direct = wtex::read_png(dir / s.images[i].file, s.images[i].transfer);
    ASSERT_TRUE(direct.ok());
    const float scale = static_cast<float>(1.0 / s.images[i].exposure);
    for (size_t k = 0; k < img->data.size(); ++k) ASSERT_EQ(img->data[k], direct->data[k] * scale);
    // And it is close to what was written (quantisation only).
    const wtex::ImageF raw = wtex_test::test_image(static_cast<int>(i));
    const double tol = (s.images[i].bit_depth == 8 ? 0.02 : 1e-4) * scale;
    for (size_t k = 0; k < img->data.size(); ++k) ASSERT_NEAR(img->data[k], raw.data[k] * scale, tol);
  }
}

TEST(SessionRoundTrip, GroundTruthIsStoredAndLoaded) {
  wtex::Session s = wtex_test::turntable_session();
  wtex::GroundTruth g;
  g.albedo_file = "truth/albedo.exr";
  wtex::SpecularTruth sp;
  sp.model = "torrance-sparrow";
  sp.ks = {0.1, 0.2, 0.3};
  sp.sigma = 0.15;
  sp.parameters = {{"roughness_map", "truth/sigma.exr"}, {"eta", 1.5}};
  g.specular = sp;
  for (size_t i = 0; i < s.images.size(); ++i) g.noise_free_images.push_back("truth/clean_" + std::to_string(i) + ".exr");
  s.ground_truth = g;

  const fs::path dir = wtex_test::scratch_dir() / "gt";
  auto writer = wtex::SessionWriter::begin(dir);
  ASSERT_TRUE(writer.ok()) << writer.error().message();
  ASSERT_TRUE(writer->write_mesh(s.mesh_file, wtex_test::tetrahedron()).ok());
  for (size_t i = 0; i < s.images.size(); ++i) {
    ASSERT_TRUE(writer->add_image(s.images[i], wtex_test::test_image(static_cast<int>(i))).ok());
    ASSERT_TRUE(writer->write_image_file(g.noise_free_images[i], wtex_test::test_image(100 + static_cast<int>(i))).ok());
  }
  ASSERT_TRUE(writer->write_image_file(g.albedo_file, wtex_test::test_image(7, 16, 16)).ok());
  auto st = writer->finish(s);
  ASSERT_TRUE(st.ok()) << st.error().message();

  auto loaded = wtex::load_session(dir);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  EXPECT_EQ(wtex::session_to_json(*loaded), wtex::session_to_json(s));
  ASSERT_TRUE(loaded->ground_truth->specular.has_value());
  EXPECT_EQ(loaded->ground_truth->specular->parameters["eta"], 1.5);
  auto albedo = wtex::load_session_albedo(*loaded);
  ASSERT_TRUE(albedo.ok()) << albedo.error().message();
  EXPECT_EQ(albedo->data, wtex_test::test_image(7, 16, 16).data);
  auto clean = wtex::load_session_noise_free_image(*loaded, 2);
  ASSERT_TRUE(clean.ok()) << clean.error().message();
  EXPECT_FLOAT_EQ(clean->data[5], wtex_test::test_image(102).data[5] / static_cast<float>(s.images[2].exposure));
}

}  // namespace
