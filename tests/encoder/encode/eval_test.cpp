#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "encode_test_util.h"

using namespace encode_test;

namespace {
struct Scored {
  nlohmann::json encode, eval;
};

nlohmann::json eval(const fs::path& session, const std::string& name, const std::string& eval_flags,
                    const std::string& json_name) {
  const fs::path dir = session.parent_path();
  std::string log;
  EXPECT_EQ(run(bin("wtex-eval").string() + " " + (dir / (name + ".wtex")).string() + " " + session.string() +
                    " --json " + (dir / json_name).string() + " " + eval_flags,
                &log),
            0)
      << log;
  return read_json(dir / json_name);
}

Scored encode_and_eval(const fs::path& session, const std::string& name, const std::string& flags,
                       const std::string& eval_flags = "") {
  Scored s;
  const fs::path dir = session.parent_path();
  std::string log;
  EXPECT_EQ(run(bin("wtex-encode").string() + " " + session.string() + " -o " + (dir / (name + ".wtex")).string() +
                    " -q --timings " + (dir / (name + ".enc.json")).string() + " " + flags,
                &log),
            0)
      << log;
  s.encode = read_json(dir / (name + ".enc.json"));
  s.eval = eval(session, name, eval_flags, name + ".eval.json");
  return s;
}
}  // namespace

// The encoder measures its error internally; wtex-eval decodes the written
// file with the independent CPU reference decoder. Both must agree.
TEST(Eval, IndependentDecodeAgreesWithTheEncodersMeasurement) {
  const fs::path s = simulated_session("sphere", sphere_scene());
  for (const std::string method : {"wavelet-texture", "image-based", "model-only"}) {
    // Texel space only: that is what the encoder measures (the image-space
    // render is checked by ImageSpaceRenderingOfTheModelMatchesTheInputViews).
    Scored r = encode_and_eval(s, method, "--method " + method + " --ratio 2", "--no-image-space");
    EXPECT_EQ(r.eval["method"], method);
    EXPECT_NEAR(r.eval["psnr_db"].get<double>(), r.encode["psnr_texel_db"].get<double>(), 0.01) << method;
    EXPECT_EQ(r.eval["bytes"].get<uint64_t>(), r.encode["container_bytes"].get<uint64_t>());
    EXPECT_EQ(r.eval["valid_samples"].get<uint64_t>(), r.encode["valid_samples"].get<uint64_t>());
    EXPECT_NEAR(r.eval["ratio"].get<double>(), r.encode["ratio"].get<double>(), 1e-9);
    EXPECT_EQ(r.eval["views"].size(), 36u);
    // The model's error by part: model-only decodes to its model, so the two
    // PSNRs are one figure; wavelet-texture's residual improves on its model.
    if (method == "image-based") {
      EXPECT_FALSE(r.eval.contains("model_split"));
    } else {
      ASSERT_TRUE(r.eval.contains("model_split")) << method;
      const double model_db = r.eval["model_split"]["model_psnr_db"].get<double>();
      if (method == "model-only") {
        EXPECT_NEAR(model_db, r.eval["psnr_db"].get<double>(), 0.01);
      } else {
        EXPECT_LT(model_db, r.eval["psnr_db"].get<double>() - 1.0);
      }
      EXPECT_GT(r.eval["model_split"]["diffuse_psnr_db"].get<double>(), 0.0);
      EXPECT_GT(r.eval["model_split"]["specular_psnr_db"].get<double>(), 0.0);
    }
    std::printf("%s: texel %.2f dB\n", method.c_str(), r.eval["psnr_db"].get<double>());
  }
}

// On a noise-free Lambert + eq. 13 sphere the model explains the pixels the
// mesh covers, so the CPU re-rendering of the input views must match them.
TEST(Eval, ImageSpaceRenderingOfTheModelMatchesTheInputViews) {
  const fs::path s = simulated_session("sphere", sphere_scene());
  Scored r = encode_and_eval(s, "image", "--method model-only");
  EXPECT_GT(r.eval["psnr_image_db"].get<double>(), 35.0);
  for (const auto& v : r.eval["views"]) EXPECT_GT(v["psnr_image_db"].get<double>(), 30.0) << v.dump();
}

TEST(Eval, SmallerDecodeBudgetGivesLowerPsnr) {
  const fs::path s = simulated_session("sphere", sphere_scene());
  // One container, decoded with every coefficient and with a quarter of each block's.
  Scored full = encode_and_eval(s, "budget", "--ratio 2", "--no-image-space");
  const nlohmann::json quarter = eval(s, "budget", "--no-image-space --budget 0.25", "budget.quarter.json");
  EXPECT_LT(quarter["psnr_db"].get<double>(), full.eval["psnr_db"].get<double>() - 0.1);
}

TEST(Eval, ContainerOfAnotherObjectIsRefused) {
  const fs::path a = simulated_session("sphere", sphere_scene());
  nlohmann::json other = sphere_scene();
  other["mesh"]["rings"] = 6;
  const fs::path b = simulated_session("small-sphere", other);
  std::string log;
  // Any container of sphere a will do: a fixed coefficient count needs no budget search.
  ASSERT_EQ(run(bin("wtex-encode").string() + " " + a.string() + " -o " + (a.parent_path() / "a.wtex").string() +
                    " -q --coefficients 5000",
                &log),
            0)
      << log;
  EXPECT_NE(run(bin("wtex-eval").string() + " " + (a.parent_path() / "a.wtex").string() + " " + b.string(), &log), 0);
  EXPECT_NE(log.find("not the same object"), std::string::npos) << log;
}

TEST(Eval, CorruptContainerGivesANamedError) {
  const fs::path s = simulated_session("sphere", sphere_scene());
  const fs::path bad = s.parent_path() / "corrupt.wtex";
  std::ofstream(bad) << "this is not a container";
  std::string log;
  EXPECT_NE(run(bin("wtex-eval").string() + " " + bad.string() + " " + s.string(), &log), 0);
  EXPECT_NE(log.find("corrupt.wtex"), std::string::npos) << log;
}
