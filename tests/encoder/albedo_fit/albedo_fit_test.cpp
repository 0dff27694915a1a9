// Issue 4's fitting target on a small scene: a faceted sphere (10 rings × 20
// segments, so smooth normals light texels whose flat face is already turned
// away from the light) with a smooth noise albedo, cast shadows on, no
// sensor noise. The fitted albedo of the measured texels (a lit, visible
// sample the fit used) must match the simulator's albedo map, and the lobe
// must come back within 5%. The fit leaves out samples read across a shadow
// edge or the faceted terminator (docs/encoder.md, "Which samples are
// valid"). With the earlier rule (one shadow ray from the texel, a light
// behind the triangle counted as unshadowed), or with --no-shadow-test, the
// measured texels scored 32.0 dB here; now 49.6 dB.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/program_runner.h"
#include "tests/support/sphere_scene.h"

namespace {

namespace fs = std::filesystem;

fs::path scratch() { return wtex_test::process_scratch("wtex_albedo_fit_test"); }

int run(const std::string& cmd, std::string* out) { return wtex_test::run_program(cmd, scratch(), out); }

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

nlohmann::json noise_sphere(const nlohmann::json& effects) {
  nlohmann::json s = wtex_test::sphere_scene_json({}, 0.4, 0.15);
  s["material"]["albedo"] = {{"source", "procedural"}, {"pattern", "noise"}, {"color_a", {0.7, 0.5, 0.3}},
                             {"color_b", {0.3, 0.4, 0.6}}, {"scale", 2.0}};
  s["effects"] = effects;
  return s;
}

// Simulates `scene`, fits it (model-only, paper storage: an 8-bit albedo,
// whose rounding alone stays above 58 dB) and returns wtex-eval's JSON.
nlohmann::json fit_and_score(const std::string& name, const nlohmann::json& scene) {
  const fs::path dir = scratch() / name;
  fs::create_directories(dir);
  std::ofstream(dir / "scene.json") << scene.dump(2);
  std::string log;
  const fs::path session = dir / "session", wtex = dir / "fit.wtex", eval = dir / "eval.json";
  EXPECT_EQ(run(wtex_test::program("wtex-simulate").string() + " " + (dir / "scene.json").string() + " -o " +
                    session.string() + " --quiet",
                &log),
            0)
      << log;
  EXPECT_EQ(run(wtex_test::program("wtex-encode").string() + " " + session.string() + " -o " + wtex.string() +
                    " -q --method model-only --storage paper",
                &log),
            0)
      << log;
  EXPECT_EQ(run(wtex_test::program("wtex-eval").string() + " " + wtex.string() + " " + session.string() +
                    " --no-image-space --json " + eval.string(),
                &log),
            0)
      << log;
  return read_json(eval);
}

}  // namespace

TEST(AlbedoFit, MeasuredTexelsMatchTheTrueAlbedoWithShadowsOn) {
  const nlohmann::json r = fit_and_score("shadows", noise_sphere({{"shadows", true}}));
  ASSERT_TRUE(r.contains("albedo")) << r.dump();
  const nlohmann::json& a = r["albedo"];
  const double measured = a["measured_psnr_db"].get<double>();
  std::printf("albedo: measured %.2f dB over %llu texels, unmeasured %.2f dB over %llu, seen %.2f dB\n", measured,
              static_cast<unsigned long long>(a["measured_texels"].get<uint64_t>()),
              a["unmeasured_psnr_db"].get<double>(),
              static_cast<unsigned long long>(a["unmeasured_texels"].get<uint64_t>()),
              a["seen_psnr_db"].get<double>());
  EXPECT_GE(measured, 45.0);
  // Most of the sphere is lit in some view: the unmeasured share is small.
  EXPECT_GT(a["measured_texels"].get<uint64_t>(), 10 * a["unmeasured_texels"].get<uint64_t>());
  const nlohmann::json& dec = r["ground_truth"]["specular_decoded"];
  EXPECT_NEAR(dec["sigma"].get<double>(), 0.15, 0.05 * 0.15);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(dec["ks"][c].get<double>(), 0.4, 0.05 * 0.4);
}

// effects.supersampling: per_axis² primary rays per pixel, and it is
// recorded; a smooth albedo on a pixel-filtered image still fits (the
// silhouette pixels, now partly covered, are left out by the N·V cut).
TEST(AlbedoFit, SupersampledRenderCostsPerAxisSquaredRaysAndStillFits) {
  const nlohmann::json r = fit_and_score("ss2", noise_sphere({{"supersampling", {{"per_axis", 2}}}}));
  const fs::path session = scratch() / "ss2" / "session";
  const nlohmann::json stats = read_json(session / "simulate_stats.json");
  EXPECT_EQ(stats["rays"]["primary"].get<uint64_t>(), 4ull * stats["pixels"].get<uint64_t>() / 2);  // 2 polarizer images per shot
  EXPECT_TRUE(stats["seconds"].contains("effect.supersampling"));
  const nlohmann::json sess = read_json(session / "session.json");
  EXPECT_EQ(sess["calibration"]["supersampling"]["per_axis"].get<int>(), 2);
  EXPECT_GE(r["albedo"]["measured_psnr_db"].get<double>(), 35.0);
}

TEST(AlbedoFit, SupersamplingOutOfRangeIsANamedError) {
  const fs::path dir = scratch() / "ss-bad";
  fs::create_directories(dir);
  std::ofstream(dir / "scene.json") << noise_sphere({{"supersampling", {{"per_axis", 0}}}}).dump(2);
  std::string log;
  EXPECT_NE(run(wtex_test::program("wtex-simulate").string() + " " + (dir / "scene.json").string() + " -o " +
                    (dir / "session").string() + " --quiet",
                &log),
            0);
  EXPECT_NE(log.find("effects.supersampling"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "session" / "session.json"));
}
