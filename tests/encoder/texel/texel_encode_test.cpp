// wtex-encode and wtex-eval on texel sessions (docs/encoder.md, "Texel
// sessions"): the reduced 8×4×8×4 grid of the paper's Oren–Nayar scene.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "common/tensor/npy.h"
#include "encoder/core/block_transform.h"
#include "encoder/core/model_fit.h"
#include "encoder/core/texel_coefficients.h"
#include "tests/support/program_runner.h"

namespace wtex::encoder {
namespace {

namespace fs = std::filesystem;

fs::path scratch() { return wtex_test::process_scratch("wtex_texel_test"); }

int run(const std::string& cmd, std::string* out = nullptr) { return wtex_test::run_program(cmd, scratch(), out); }

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// oren-nayar-4d.json with 8 light and 8 view azimuths (periodic, 45° apart)
// and 4 zeniths of each (10°..70°, open), simulated once per process.
fs::path texel_session() {
  const fs::path dir = scratch() / "on";
  if (fs::exists(dir / "session.json")) return dir;
  nlohmann::json s = read_json(fs::path(WTEX_SOURCE_DIR) / "assets/scenes/oren-nayar-4d.json");
  for (const char* a : {"light_azimuth", "view_azimuth"}) s["rig"][a].update({{"step", 45}, {"count", 8}});
  for (const char* a : {"light_zenith", "view_zenith"}) s["rig"][a].update({{"start", 10}, {"step", 20}, {"count", 4}});
  std::ofstream(scratch() / "on.json") << s.dump();
  std::string log;
  const std::string cmd = wtex_test::program("wtex-simulate").string() + " " + (scratch() / "on.json").string() +
                          " -o " + dir.string() + " --quiet";
  if (run(cmd, &log) != 0) throw std::runtime_error("wtex-simulate: " + log);
  return dir;
}

struct Encoded {
  int rc = -1;
  std::string log;
  nlohmann::json report;
};

Encoded encode(const fs::path& session, const std::string& name, const std::string& flags) {
  Encoded r;
  const fs::path json = scratch() / (name + ".json");
  r.rc = run(wtex_test::program("wtex-encode").string() + " " + session.string() + " -o " +
                 (scratch() / (name + ".wtex")).string() + " --timings " + json.string() + " -q --force " + flags,
             &r.log);
  if (r.rc == 0) r.report = read_json(json);
  return r;
}

nlohmann::json eval(const std::string& name, const fs::path& session, const std::string& flags = "") {
  const fs::path json = scratch() / (name + ".eval.json");
  std::string log;
  const int rc = run(wtex_test::program("wtex-eval").string() + " " + (scratch() / (name + ".wtex")).string() + " " +
                         session.string() + " --json " + json.string() + " --force " + flags,
                     &log);
  EXPECT_EQ(rc, 0) << log;
  return rc == 0 ? read_json(json) : nlohmann::json();
}

TEST(TexelEncode, EveryApplicableMethodEncodesAndWtexEvalAgrees) {
  const fs::path s = texel_session();
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"wt", "--ratio 20"},
      {"wt_paper", "--storage paper --ratio 5"},
      {"wt_psnr", "--psnr 55"},
      {"mo", "--method model-only"},
      {"ib", "--method image-based --ratio 20"},
      {"mallat", "--ratio 20 --decomposition mallat"},
      {"eigen", "--method eigen-texture --coefficients 4"}};
  for (const auto& [name, flags] : runs) {
    SCOPED_TRACE(name);
    Encoded r = encode(s, name, flags);
    ASSERT_EQ(r.rc, 0) << r.log;
    EXPECT_EQ(r.report["faces"].get<int>(), 1);
    EXPECT_EQ(r.report["grid_points"].get<int>(), 8 * 4 * 8 * 4);
    EXPECT_EQ(r.report["valid_samples"].get<uint64_t>(), 8u * 4 * 8 * 4 * 16 * 16);
    const nlohmann::json e = eval(name, s);
    EXPECT_NEAR(e["psnr_db"].get<double>(), r.report["psnr_texel_db"].get<double>(), 0.01);
    EXPECT_TRUE(e["psnr_image_db"].is_null());  // no images to re-render
  }
  // The residual carries what Lambert cannot: far above the model alone.
  const double model_db = read_json(scratch() / "mo.json")["psnr_texel_db"].get<double>();
  EXPECT_GT(read_json(scratch() / "wt.json")["psnr_texel_db"].get<double>(), model_db + 20);
  // PCA over the whole square patch (not the triangle half of a mesh patch):
  // the noise-free patch is albedo × shading, nearly rank 1, so four
  // eigen-vectors hold it.
  EXPECT_GT(read_json(scratch() / "eigen.json")["psnr_texel_db"].get<double>(), model_db + 20);
}

TEST(TexelEncode, EigenTextureBelowItsBudgetSaysSo) {
  // Every eigen-vector at the finest step fits in far less than 1/5 of the raw bytes.
  Encoded r = encode(texel_session(), "eigen_ratio", "--method eigen-texture --ratio 5");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_GT(r.report["ratio"].get<double>(), 5 * 1.5);
  EXPECT_NE(r.report["budget_note"].get<std::string>().find("every eigen-vector"), std::string::npos);
}

TEST(TexelEncode, JpegTwoThousandIsRefusedByName) {
  Encoded r = encode(texel_session(), "j2k", "--method jpeg2000 --ratio 20");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.log.find("texel session"), std::string::npos) << r.log;
  EXPECT_FALSE(fs::exists(scratch() / "j2k.wtex"));
}

TEST(TexelEncode, DirectCoefficientsEqualTheStreamedTransform) {
  SamplingOptions so;
  auto sampled = sample_session(texel_session(), so, 2);
  ASSERT_TRUE(sampled.ok()) << sampled.error().message();
  const SampledSession& s = *sampled.value();
  EncodeReport report;
  const FittedModel model = fit_reflection_model(s, FitOptions{}, 2, report).value();
  const BlockTransform t = make_block_transform(16, s.grid, TransformOptions{}).value();
  ASSERT_TRUE(TexelCoefficients::applies(s, t));
  const TexelCoefficients direct = TexelCoefficients::build(s, t, 2).value();
  ResidualContext ctx;
  ctx.setup = &s.setup;
  ctx.albedo = &model.albedo;
  ctx.lobe = model.lobe;
  std::vector<float> blocks[3];
  std::vector<uint8_t> present;
  ASSERT_TRUE(build_face_blocks(ctx, s.samples(), 0, blocks, present).ok());
  for (uint32_t c = 0; c < 3; ++c) {
    const Tensor<float> streamed = forward_block(t, blocks[c]).value();
    const Tensor<float> derived = direct.coefficients(c, ctx).value();
    double err = 0, energy = 0;
    for (size_t i = 0; i < streamed.size(); ++i) {
      err = std::max(err, std::fabs(double(streamed[i]) - derived[i]));
      energy = std::max(energy, std::fabs(double(streamed[i])));
    }
    EXPECT_LT(err, 1e-5 * energy) << "channel " << c;
  }
}

TEST(TexelEncode, NonFiniteSamplesAreMaskedAndCounted) {
  const fs::path src = texel_session(), dir = scratch() / "masked";
  fs::remove_all(dir);
  fs::copy(src, dir, fs::copy_options::recursive);
  auto tensor = read_npy_as<float>(dir / "texels.npy").value();
  // Three texels of three grid points lose a polarizer value.
  for (size_t k : {size_t(5), size_t(7777), size_t(123456)}) tensor[k * 97 % tensor.size()] = std::nanf("");
  tensor[42] = INFINITY;
  ASSERT_TRUE(write_npy(dir / "texels.npy", tensor).ok());
  Encoded r = encode(dir, "masked", "--ratio 20");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(r.report["masked_samples"].get<uint64_t>(), 4u);
  EXPECT_EQ(r.report["valid_samples"].get<uint64_t>(), 8u * 4 * 8 * 4 * 16 * 16 - 4);
  const nlohmann::json e = eval("masked", dir);
  EXPECT_NEAR(e["psnr_db"].get<double>(), r.report["psnr_texel_db"].get<double>(), 0.01);
}

TEST(TexelEncode, EvalAtAPointBetweenGridValues) {
  const fs::path s = texel_session();
  ASSERT_EQ(encode(s, "at", "--ratio 20").rc, 0);
  // A grid point is scored; a point between grid values is decoded and imaged.
  const nlohmann::json on = eval("at", s, "--at light_azimuth=45,view_zenith=30");
  EXPECT_TRUE(on["on_grid"].get<bool>());
  EXPECT_GT(on["psnr_db"].get<double>(), 40.0);
  const nlohmann::json off = eval("at", s, "--at light_azimuth=67.5,view_zenith=40 --at-images " + (scratch() / "at_img").string());
  EXPECT_FALSE(off["on_grid"].get<bool>());
  EXPECT_TRUE(off["model_evaluated"].get<bool>());
  for (const char* f : {"decoded.png", "decoded.exr", "model.png", "residual.exr"})
    EXPECT_TRUE(fs::exists(scratch() / "at_img" / f)) << f;
  std::string log;
  EXPECT_EQ(run(wtex_test::program("wtex-eval").string() + " " + (scratch() / "at.wtex").string() + " " + s.string() +
                    " --at lamp_angle=3",
                &log),
            1);
  EXPECT_NE(log.find("lamp_angle"), std::string::npos) << log;
}

TEST(TexelEncode, APatchSizeOtherThanTheTensorsIsRefused) {
  Encoded r = encode(texel_session(), "m8", "-m 8 --ratio 20");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.log.find("--patch-size 16"), std::string::npos) << r.log;
}

}  // namespace
}  // namespace wtex::encoder
