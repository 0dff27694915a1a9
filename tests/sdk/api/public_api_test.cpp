// The public CPU API (sdk/include/wavetex/wavetex.h) from the build tree, on
// the tiny_container fixture: what open() reports, the atlases' shapes,
// a render that covers the object, and errors that name the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <wavetex/wavetex.h>

namespace {

const std::string kContainer = WTEX_TINY_CONTAINER;

// The message of the wavetex::Error `f` throws ("" when it throws none).
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const wavetex::Error& e) {
    return e.what();
  }
  return "";
}

TEST(PublicApi, OpenReportsTheContainer) {
  const wavetex::Object o = wavetex::Object::open(kContainer);
  const wavetex::ObjectInfo& i = o.info();
  EXPECT_EQ(i.method, "wavelet-texture");
  EXPECT_EQ(i.face_count, 120u);  // 6 rings x 12 segments x 2, less the 2 x 12 zero-area pole triangles
  EXPECT_EQ(i.view_count, 8u);
  EXPECT_EQ(i.patch_size, 8u);
  EXPECT_TRUE(i.has_albedo && i.has_residual && i.lobe.present);
  EXPECT_GT(i.lobe.sigma, 0.0f);
  EXPECT_STREQ(wavetex::version(), WTEX_PROJECT_VERSION);
}

TEST(PublicApi, AtlasesAndRender) {
  const wavetex::Object o = wavetex::Object::open(kContainer);
  const wavetex::Image a = o.albedo_atlas();
  EXPECT_EQ(a.width, o.info().atlas_width);
  EXPECT_EQ(a.channels, 3u);
  EXPECT_EQ(a.pixels.size(), size_t(a.width) * a.height * 3);
  const wavetex::Image r = o.residual_atlas(1);
  EXPECT_EQ(r.pixels.size(), a.pixels.size());
  double energy = 0, coarse_energy = 0;
  for (float v : r.pixels) energy += double(v) * v;
  for (float v : o.residual_atlas(1, 0.05).pixels) coarse_energy += double(v) * v;
  EXPECT_GT(energy, 0.0);
  EXPECT_NE(energy, coarse_energy) << "the budget decodes fewer coefficients";
  const wavetex::Image f = o.render_view(1, 32, 32);
  ASSERT_EQ(f.width, 32u);
  ASSERT_EQ(f.channels, 4u);
  size_t covered = 0;
  for (size_t p = 0; p < 32 * 32; ++p) covered += f.pixels[p * 4 + 3] > 0.5f;
  EXPECT_GT(covered, 100u) << "the sphere fills the middle of the frame";
  EXPECT_LT(covered, 32u * 32u);
}

TEST(PublicApi, ErrorsNameTheFile) {
  const std::string missing = "/nonexistent/none.wtex";
  EXPECT_NE(error_of([&] { wavetex::Object::open(missing); }).find(missing), std::string::npos);
  const wavetex::Object o = wavetex::Object::open(kContainer);
  const std::string view = error_of([&] { o.render_view(99); });
  EXPECT_NE(view.find(kContainer), std::string::npos) << view;
  EXPECT_NE(view.find("99"), std::string::npos) << view;
  const std::string budget = error_of([&] { o.residual_atlas(0, 0.0); });
  EXPECT_NE(budget.find("budget"), std::string::npos) << budget;
}

}  // namespace
