// Paper eqs. 6–7 in rendered images: parallel polarizer = I_d/2 + I_s,
// crossed = I_d/2, and with an extinction ratio e the crossed image leaks e·I_s.
#include <gtest/gtest.h>

#include "common/session/session_io.h"
#include "tests/simulate/sim_test_util.h"

namespace wtex::sim {
namespace {

ImageF image_of(const std::filesystem::path& dir, size_t i) {
  auto s = load_session(dir);
  EXPECT_TRUE(s.ok()) << s.error().message();
  auto img = load_session_image(s.value(), i);
  EXPECT_TRUE(img.ok()) << img.error().message();
  return img.value();
}

TEST(PolarizerImages, CrossedBlocksSpecularUpToTheExtinctionRatio) {
  test::ScratchDir dir;
  nlohmann::json diffuse_only = test::small_sphere_scene();
  diffuse_only["rig"]["steps"] = 2;  // the fewest a turntable axis takes
  nlohmann::json shiny = diffuse_only;
  shiny["material"]["specular"] = {{"model", "torrance-sparrow"}, {"ks", {0.5, 0.5, 0.5}}, {"sigma", 0.3}};
  nlohmann::json leaky = shiny;
  const double e = 0.05;
  leaky["effects"] = {{"polarizer_leakage", {{"extinction_ratio", e}}}};
  SimulateStats s1, s2, s3;
  test::simulate_ok(test::write_scene(dir.path(), "d.json", diffuse_only), dir / "d", s1);
  test::simulate_ok(test::write_scene(dir.path(), "s.json", shiny), dir / "s", s2);
  test::simulate_ok(test::write_scene(dir.path(), "l.json", leaky), dir / "l", s3);

  const ImageF d_par = image_of(dir / "d", 0), d_cross = image_of(dir / "d", 1);
  const ImageF s_par = image_of(dir / "s", 0), s_cross = image_of(dir / "s", 1);
  const ImageF l_par = image_of(dir / "l", 0), l_cross = image_of(dir / "l", 1);
  double specular_energy = 0;
  for (size_t i = 0; i < d_par.data.size(); ++i) {
    EXPECT_EQ(d_par.data[i], d_cross.data[i]);   // no specular: both = I_d/2
    EXPECT_NEAR(s_cross.data[i], d_par.data[i], 1e-6f);  // crossed = I_d/2
    const float i_s = s_par.data[i] - s_cross.data[i];
    EXPECT_GE(i_s, -1e-6f);
    specular_energy += i_s;
    EXPECT_NEAR(l_cross.data[i], d_par.data[i] + e * i_s, 1e-5f);
    EXPECT_NEAR(l_par.data[i], s_par.data[i], 1e-5f);
  }
  EXPECT_GT(specular_energy, 1.0);  // the scene does have a highlight
}

}  // namespace
}  // namespace wtex::sim
