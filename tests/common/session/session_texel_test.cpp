// Texel-space sessions: one .npy tensor (axes..., polarizer, h, w, c).
#include <gtest/gtest.h>

#include "common/session/session_io.h"
#include "common/tensor/npy.h"
#include "tests/common/image/scratch_dir.h"
#include "tests/common/session/session_fixture.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

wtex::Session texel_session() {
  wtex::Session s;
  s.kind = wtex::SessionKind::Texel;
  s.lights = {{glm::dvec3(0, 0, 1), wtex::LightFrame::Object, glm::dvec3(1)}};
  s.axes = {{"light_azimuth", {0, 90, 180, 270}, true, "deg"}, {"light_zenith", {10, 40, 70}, false, "deg"}};
  wtex::TexelData t;
  t.file = "texels.npy";
  t.shape = {4, 3, 2, 5, 6, 3};
  t.polarizer_deg = {0, 90};
  s.texel = t;
  return s;
}

void write_texels(wtex::SessionWriter& w, const std::vector<size_t>& shape) {
  auto path = w.path_for("texels.npy");
  ASSERT_TRUE(path.ok());
  wtex::Tensor<float> tensor(shape);
  for (size_t i = 0; i < tensor.size(); ++i) tensor[i] = static_cast<float>(i) * 0.01f;
  ASSERT_TRUE(wtex::write_npy(*path, tensor).ok());
}

TEST(TexelSession, RoundTrip) {
  const fs::path dir = wtex_test::scratch_dir() / "texel";
  const wtex::Session s = texel_session();
  auto w = wtex::SessionWriter::begin(dir);
  ASSERT_TRUE(w.ok());
  write_texels(*w, {4, 3, 2, 5, 6, 3});
  auto st = w->finish(s);
  ASSERT_TRUE(st.ok()) << st.error().message();
  auto loaded = wtex::load_session(dir);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  EXPECT_EQ(loaded->kind, wtex::SessionKind::Texel);
  EXPECT_EQ(wtex::session_to_json(*loaded), wtex::session_to_json(s));
  auto tensor = wtex::read_npy_as<float>(wtex::session_file_path(*loaded, loaded->texel->file));
  ASSERT_TRUE(tensor.ok());
  EXPECT_EQ(tensor->shape(), (wtex::Shape{4, 3, 2, 5, 6, 3}));
  EXPECT_FALSE(wtex::load_session_image(*loaded, 0).ok());
}

TEST(TexelSession, DeclaredShapeMustMatchTheFile) {
  const fs::path root = wtex_test::scratch_dir();
  auto w = wtex::SessionWriter::begin(root / "texel");
  ASSERT_TRUE(w.ok());
  write_texels(*w, {4, 3, 2, 5, 7, 3});  // width 7, session says 6
  auto st = w->finish(texel_session());
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message().find("texel.shape: differs from the file's shape (4, 3, 2, 5, 7, 3)"),
            std::string::npos)
      << st.error().message();
  EXPECT_FALSE(fs::exists(root / "texel"));
}

TEST(TexelSession, ShapeMustFollowTheAxes) {
  const fs::path root = wtex_test::scratch_dir();
  wtex::Session s = texel_session();
  s.texel->shape[1] = 4;  // axis light_zenith has 3 values
  auto w = wtex::SessionWriter::begin(root / "texel");
  ASSERT_TRUE(w.ok());
  write_texels(*w, {4, 4, 2, 5, 6, 3});
  auto st = w->finish(s);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message().find("texel.shape[1]: 4 differs from the 3 values of axis 'light_zenith'"),
            std::string::npos)
      << st.error().message();
}

TEST(TexelSession, NeedsTwoPolarizerAnglesAndFloat32) {
  const fs::path root = wtex_test::scratch_dir();
  wtex::Session s = texel_session();
  s.texel->polarizer_deg = {0, 0};
  {
    auto w = wtex::SessionWriter::begin(root / "a");
    ASSERT_TRUE(w.ok());
    write_texels(*w, {4, 3, 2, 5, 6, 3});
    auto st = w->finish(s);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message().find("texel.polarizer_deg: at least 2 distinct"), std::string::npos)
        << st.error().message();
  }
  s = texel_session();
  s.texel->dtype = "<f8";
  auto w = wtex::SessionWriter::begin(root / "b");
  ASSERT_TRUE(w.ok());
  write_texels(*w, {4, 3, 2, 5, 6, 3});
  auto st = w->finish(s);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message().find("texel.dtype"), std::string::npos) << st.error().message();
}

TEST(TexelSession, AtMostFourAxesSoTheTensorFitsTheNpyRank) {
  const fs::path root = wtex_test::scratch_dir();
  wtex::Session s = texel_session();
  s.axes = {{"light_azimuth", {0, 180}, true, "deg"}, {"light_zenith", {10, 40}, false, "deg"},
            {"view_azimuth", {0, 180}, true, "deg"},  {"view_zenith", {10, 40}, false, "deg"},
            {"wavelength", {450, 550}, false, "nm"}};
  s.texel->shape = {2, 2, 2, 2, 2, 2, 5, 6, 3};  // rank 9: no .npy file can hold it
  auto w = wtex::SessionWriter::begin(root / "texel");
  ASSERT_TRUE(w.ok());
  auto st = w->finish(s);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().code(), wtex::ErrorCode::LimitExceeded) << st.error().message();
  EXPECT_NE(st.error().message().find("axes: 5 sampling axes; texel sessions have at most 4"), std::string::npos)
      << st.error().message();
  EXPECT_FALSE(fs::exists(root / "texel"));
}

TEST(TexelSession, FourAxesLoad) {
  const fs::path dir = wtex_test::scratch_dir() / "texel";
  wtex::Session s = texel_session();
  s.axes = {{"light_azimuth", {0, 180}, true, "deg"}, {"light_zenith", {10, 40}, false, "deg"},
            {"view_azimuth", {0, 120, 240}, true, "deg"}, {"view_zenith", {10, 40}, false, "deg"}};
  s.texel->shape = {2, 2, 3, 2, 2, 5, 6, 3};
  auto w = wtex::SessionWriter::begin(dir);
  ASSERT_TRUE(w.ok());
  write_texels(*w, {2, 2, 3, 2, 2, 5, 6, 3});
  auto st = w->finish(s);
  ASSERT_TRUE(st.ok()) << st.error().message();
  auto loaded = wtex::load_session(dir);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  EXPECT_EQ(wtex::grid_point_count(*loaded), 24u);
}

}  // namespace
