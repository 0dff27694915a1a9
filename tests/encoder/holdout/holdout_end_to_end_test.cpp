// wtex-encode --holdout every=2 and wtex-eval --holdout every=2 on a small
// simulated session whose rough diffuse reflection (Oren-Nayar) the fitted
// Lambert model cannot explain: the residual carries real signal that varies
// smoothly with the view, so interpolating it must beat the model alone.
// (A sharp highlight that moves across the surface between views does not
// interpolate this way; docs/results.md reports that case on fish.)
#include <gtest/gtest.h>

#include "tests/encoder/encode/encode_test_util.h"

using namespace encode_test;

namespace {

nlohmann::json rough_sphere() {
  nlohmann::json s = sphere_scene();
  s["material"]["diffuse"] = {{"model", "oren-nayar"}, {"sigma", 1.0}};
  s["material"]["specular"] = {{"model", "none"}};
  return s;
}

nlohmann::json encode_and_score(const fs::path& session, const std::string& name, const std::string& method) {
  const fs::path dir = session.parent_path();
  const fs::path wtex = dir / (name + ".wtex"), json = dir / (name + ".eval.json");
  std::string log;
  EXPECT_EQ(run(bin("wtex-encode").string() + " " + session.string() + " -o " + wtex.string() +
                    " -q --ratio 4 --holdout every=2 --method " + method,
                &log),
            0)
      << log;
  EXPECT_EQ(run(bin("wtex-eval").string() + " " + wtex.string() + " " + session.string() + " --holdout every=2 --json " +
                    json.string(),
                &log),
            0)
      << log;
  return read_json(json);
}

TEST(HoldoutEndToEnd, HeldOutViewsAreScoredByInterpolationAndBeatTheModelAlone) {
  const fs::path s = simulated_session("rough-sphere", rough_sphere());
  const nlohmann::json wt = encode_and_score(s, "holdout-wt", "wavelet-texture");
  const nlohmann::json model = encode_and_score(s, "holdout-model", "model-only");
  ASSERT_EQ(wt["views"].size(), 18u);  // the 18 odd views of 36
  for (const auto& v : wt["views"]) {
    EXPECT_EQ(v["view"].get<int>() % 2, 1) << v.dump();
    EXPECT_TRUE(v["psnr_db"].is_number()) << v.dump();
  }
  EXPECT_EQ(wt["holdout"]["every"], 2);
  const double wt_db = wt["psnr_db"].get<double>(), model_db = model["psnr_db"].get<double>();
  std::printf("held-out views: wavelet-texture %.2f dB, model only %.2f dB\n", wt_db, model_db);
  // The interpolated residual must add what the model misses on views it never saw.
  EXPECT_GT(wt_db, model_db + 0.5);
}

TEST(HoldoutEndToEnd, EvalRefusesAMismatchedHoldout) {
  const fs::path s = simulated_session("rough-sphere", rough_sphere());
  const fs::path dir = s.parent_path();
  std::string log;
  ASSERT_EQ(run(bin("wtex-encode").string() + " " + s.string() + " -o " + (dir / "full.wtex").string() + " -q --ratio 4",
                &log),
            0)
      << log;
  // A container with every view scored as if views were held out.
  EXPECT_NE(run(bin("wtex-eval").string() + " " + (dir / "full.wtex").string() + " " + s.string() + " --holdout every=2",
                &log),
            0);
  EXPECT_NE(log.find("needs a container encoded with --holdout"), std::string::npos) << log;
  // A held-out container scored without --holdout.
  ASSERT_EQ(run(bin("wtex-encode").string() + " " + s.string() + " -o " + (dir / "half.wtex").string() +
                    " -q --ratio 4 --holdout every=2",
                &log),
            0)
      << log;
  EXPECT_NE(run(bin("wtex-eval").string() + " " + (dir / "half.wtex").string() + " " + s.string(), &log), 0);
  EXPECT_NE(log.find("--holdout every=K"), std::string::npos) << log;
  // A bad spec names itself.
  EXPECT_NE(run(bin("wtex-encode").string() + " " + s.string() + " -o " + (dir / "x.wtex").string() +
                    " -q --holdout every=1",
                &log),
            0);
  EXPECT_NE(log.find("every=K"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "x.wtex"));
}

}  // namespace
