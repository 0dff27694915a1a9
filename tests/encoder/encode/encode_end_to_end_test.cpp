#include <gtest/gtest.h>

#include <cmath>

#include "common/container/container_reader.h"
#include "encode_test_util.h"

using namespace encode_test;

namespace {

struct Encoded {
  int rc = -1;
  std::string log;
  nlohmann::json report;
};

Encoded encode(const fs::path& session, const std::string& name, const std::string& flags) {
  Encoded e;
  const fs::path out = session.parent_path() / (name + ".wtex");
  const fs::path timings = session.parent_path() / (name + ".json");
  e.rc = run(bin("wtex-encode").string() + " " + session.string() + " -o " + out.string() + " --timings " +
                 timings.string() + " -q " + flags,
             &e.log);
  if (e.rc == 0) e.report = read_json(timings);
  return e;
}

}  // namespace

TEST(Encode, FitRecoversTheSimulatedLobeWithinFivePercent) {
  const fs::path s = simulated_session("sphere", sphere_scene(0.4, 0.15));
  Encoded e = encode(s, "fit", "--method model-only");
  ASSERT_EQ(e.rc, 0) << e.log;
  const auto& sp = e.report["specular"];
  EXPECT_NEAR(sp["sigma"].get<double>(), 0.15, 0.05 * 0.15);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(sp["ks"][c].get<double>(), 0.4, 0.05 * 0.4);
  // A noise-free Lambert + eq. 13 sphere is what the model describes.
  EXPECT_GT(e.report["psnr_texel_db"].get<double>(), 35.0);
}

TEST(Encode, PsnrTargetIsMetWithinTolerance) {
  const fs::path s = simulated_session("sphere", sphere_scene(0.4, 0.15));
  // Above what the model alone reaches (about 48 dB on this sphere).
  Encoded e = encode(s, "psnr", "--psnr 55");
  ASSERT_EQ(e.rc, 0) << e.log;
  const double p = e.report["psnr_texel_db"].get<double>();
  EXPECT_GE(p, 55.0);
  EXPECT_LE(p, 55.3);
}

TEST(Encode, RatioBudgetIsMatchedAndTheContainerReadsBack) {
  const fs::path s = simulated_session("sphere", sphere_scene(0.4, 0.15));
  Encoded e = encode(s, "ratio", "--ratio 2.5");
  ASSERT_EQ(e.rc, 0) << e.log;
  EXPECT_NEAR(e.report["ratio"].get<double>(), 2.5, 0.03 * 2.5);
  auto c = wtex::container::read_container(s.parent_path() / "ratio.wtex");
  ASSERT_TRUE(c.ok()) << c.error().message();
  ASSERT_TRUE(c->view().coefficients.has_value());
  EXPECT_EQ(c->view().coefficients->entry_count(), e.report["coefficients_kept"].get<uint64_t>());
  EXPECT_EQ(c->view().metadata.method, "wavelet-texture");
  ASSERT_EQ(c->view().metadata.sampling_axes.size(), 1u);
  EXPECT_TRUE(c->view().metadata.sampling_axes[0].periodic);
}

TEST(Encode, WaveletTextureBeatsImageBasedAndModelOnlyAtTheSameRatio) {
  const fs::path s = simulated_session("sphere", sphere_scene(0.4, 0.15));
  Encoded wt = encode(s, "wt", "--ratio 2.5");
  Encoded ib = encode(s, "ib", "--ratio 2.5 --method image-based");
  Encoded mo = encode(s, "mo", "--method model-only");
  ASSERT_EQ(wt.rc, 0) << wt.log;
  ASSERT_EQ(ib.rc, 0) << ib.log;
  ASSERT_EQ(mo.rc, 0) << mo.log;
  EXPECT_GT(wt.report["psnr_texel_db"].get<double>(), ib.report["psnr_texel_db"].get<double>());
  EXPECT_GE(wt.report["psnr_texel_db"].get<double>(), mo.report["psnr_texel_db"].get<double>());
}

TEST(Encode, DroppedEnergyBoundsTheMeasuredError) {
  // Parseval: the error at the measured samples is part of the dropped energy.
  const fs::path s = simulated_session("sphere", sphere_scene(0.4, 0.15));
  Encoded e = encode(s, "energy", "--coefficients 2000");
  ASSERT_EQ(e.rc, 0) << e.log;
  EXPECT_EQ(e.report["coefficients_kept"].get<uint64_t>(), 2000u);
  const double mse = std::pow(10.0, -e.report["psnr_texel_db"].get<double>() / 10.0);
  const double measured = mse * 3.0 * e.report["valid_samples"].get<double>();
  EXPECT_LE(measured, e.report["dropped_energy"].get<double>() * (1 + 1e-3) + 1e-9);
}

TEST(Encode, InverseSquareLightsAreModelled) {
  // The light's strength then changes over the surface and between views;
  // a model that ignored the session's falloff could not fit it.
  nlohmann::json scene = sphere_scene(0.4, 0.15);
  scene["lights"][0]["falloff"] = "inverse-square";
  scene["lights"][0]["intensity"] = {16.0, 16.0, 16.0};
  const fs::path s = simulated_session("sphere-inverse-square", scene);
  Encoded e = encode(s, "falloff", "--method model-only");
  ASSERT_EQ(e.rc, 0) << e.log;
  EXPECT_GT(e.report["psnr_texel_db"].get<double>(), 35.0);
  EXPECT_NEAR(e.report["specular"]["sigma"].get<double>(), 0.15, 0.05 * 0.15);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(e.report["specular"]["ks"][c].get<double>(), 0.4, 0.05 * 0.4);
}
