// wtex-encode --method eigen-texture | jpeg2000 end to end on a small
// simulated session: the file lands on the byte target, wtex-eval decodes it
// to the PSNR the encoder measured, more bytes give a better PSNR, PCA with
// every component reproduces the input, the decoded JPEG 2000 atlases are
// OpenJPEG's decode of the stored codestreams, wtex-rd matches the sizes,
// and impossible budgets leave no file.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>

#include "common/baselines/baseline_decoder.h"
#include "common/baselines/jpeg2000_codec.h"
#include "common/container/container_reader.h"
#include "encode_test_util.h"

using namespace encode_test;

namespace {

struct EncodeRun {
  int rc = 0;
  std::string log;
  fs::path file;
  nlohmann::json encode, eval;
};

EncodeRun encode(const fs::path& session, const std::string& name, const std::string& flags, bool evaluate) {
  EncodeRun r;
  const fs::path dir = session.parent_path();
  r.file = dir / (name + ".wtex");
  r.rc = run(bin("wtex-encode").string() + " " + session.string() + " -o " + r.file.string() + " -q --timings " +
                 (dir / (name + ".enc.json")).string() + " " + flags,
             &r.log);
  if (r.rc != 0) return r;
  r.encode = read_json(dir / (name + ".enc.json"));
  if (evaluate) {
    std::string log;
    EXPECT_EQ(run(bin("wtex-eval").string() + " " + r.file.string() + " " + session.string() + " --json " +
                      (dir / (name + ".eval.json")).string(),
                  &log),
              0)
        << log;
    r.eval = read_json(dir / (name + ".eval.json"));
  }
  return r;
}

fs::path session() { return simulated_session("sphere", sphere_scene()); }

}  // namespace

TEST(BaselineEncode, EachMethodLandsOnTheTargetAndRoundTripsThroughEval) {
  const fs::path s = session();
  for (const std::string method : {"eigen-texture", "jpeg2000"}) {
    EncodeRun r = encode(s, "rt_" + method, "--method " + method + " --ratio 12", true);
    ASSERT_EQ(r.rc, 0) << r.log;
    EXPECT_EQ(r.encode["method"], method);
    EXPECT_EQ(r.eval["method"], method);
    const double target = r.encode["raw_bytes"].get<double>() / 12.0;
    EXPECT_NEAR(r.encode["container_bytes"].get<double>() / target, 1.0, 0.03) << method;
    EXPECT_EQ(r.eval["bytes"].get<uint64_t>(), r.encode["container_bytes"].get<uint64_t>()) << method;
    EXPECT_NEAR(r.eval["psnr_db"].get<double>(), r.encode["psnr_texel_db"].get<double>(), 0.01) << method;
    // A real reconstruction, not the zero image (which scores about 8 dB here).
    EXPECT_GT(r.eval["psnr_db"].get<double>(), 25.0) << method;
    EXPECT_GT(r.eval["psnr_image_db"].get<double>(), 20.0) << method;
    EXPECT_EQ(r.eval["views"].size(), 36u);
    // The file holds its own section and no model.
    auto c = wtex::container::read_container(r.file);
    ASSERT_TRUE(c.ok()) << c.error().message();
    EXPECT_FALSE((*c)->diffuse.has_value());
    EXPECT_FALSE((*c)->coefficients.has_value());
    EXPECT_EQ((*c)->eigen_texture.has_value(), method == "eigen-texture");
    EXPECT_EQ((*c)->jpeg2000.has_value(), method == "jpeg2000");
    std::printf("%s at 12:1: texel %.2f dB, image %.2f dB\n", method.c_str(), r.eval["psnr_db"].get<double>(),
                r.eval["psnr_image_db"].get<double>());
  }
}

TEST(BaselineEncode, PsnrRisesWithBytes) {
  const fs::path s = session();
  for (const std::string method : {"eigen-texture", "jpeg2000"}) {
    double last = 1e9;
    for (int ratio : {8, 16, 32}) {
      EncodeRun r = encode(s, "mono_" + method + std::to_string(ratio), "--method " + method + " --ratio " + std::to_string(ratio), false);
      ASSERT_EQ(r.rc, 0) << r.log;
      const double p = r.encode["psnr_texel_db"].get<double>();
      EXPECT_LT(p, last) << method << " at " << ratio << ":1";
      last = p;
    }
  }
}

TEST(BaselineEncode, PcaWithEveryComponentReproducesTheInput) {
  const fs::path s = session();
  EncodeRun all = encode(s, "pca_all", "--method eigen-texture --coefficients 100000000", true);
  ASSERT_EQ(all.rc, 0) << all.log;
  EXPECT_GT(all.eval["psnr_db"].get<double>(), 60.0);
  EncodeRun one = encode(s, "pca_one", "--method eigen-texture --coefficients 1", false);
  ASSERT_EQ(one.rc, 0) << one.log;
  EXPECT_EQ(one.encode["coefficients_kept"].get<uint64_t>(), 1u);
  EXPECT_LT(one.encode["psnr_texel_db"].get<double>(), all.eval["psnr_db"].get<double>() - 10.0);
  std::printf("PCA with all %llu eigen-vectors: %.2f dB; with one: %.2f dB\n",
              static_cast<unsigned long long>(all.encode["coefficients_kept"].get<uint64_t>()),
              all.eval["psnr_db"].get<double>(), one.encode["psnr_texel_db"].get<double>());
}

TEST(BaselineEncode, JpegAtlasDecodeIsOpenJpegsDecodeOfTheStoredCodestream) {
  const fs::path s = session();
  EncodeRun r = encode(s, "j2k_atlas", "--method jpeg2000 --ratio 10", false);
  ASSERT_EQ(r.rc, 0) << r.log;
  auto c = wtex::container::read_container(r.file);
  ASSERT_TRUE(c.ok()) << c.error().message();
  const wtex::container::Jpeg2000Params& j = *(*c)->jpeg2000;
  auto dec = wtex::baselines::make_baseline_decoder(c->view(), r.file.string(), 1);
  ASSERT_TRUE(dec.ok()) << dec.error().message();
  const uint32_t m = (*c)->atlas.patch_size;
  const size_t G = j.codestreams.size();
  const size_t view = G / 3;
  auto atlas = wtex::baselines::decode_j2k(j.codestreams[view], j.width, j.height, j.precision, "view");
  ASSERT_TRUE(atlas.ok()) << atlas.error().message();
  const size_t plane = static_cast<size_t>(j.width) * j.height;
  size_t checked = 0, wrong = 0;
  std::array<std::vector<float>, 3> blocks;
  for (size_t f = 0; f < (*c)->atlas.face_count(); f += 7) {
    ASSERT_TRUE(dec.value()->decode_face(f, blocks).ok());
    const auto o = (*c)->atlas.origins[f];
    for (uint32_t ch = 0; ch < 3; ++ch)
      for (uint32_t x = 0; x < m; ++x)
        for (uint32_t y = 0; y < m; ++y) {
          const float want = atlas->samples[ch * plane + (o.y + y) * j.width + o.x + x] * j.scale;
          wrong += blocks[ch][(static_cast<size_t>(x) * m + y) * G + view] != want;
          ++checked;
        }
  }
  EXPECT_GT(checked, 1000u);
  EXPECT_EQ(wrong, 0u);
}

TEST(BaselineEncode, ImpossibleBudgetsAndPaperStorageLeaveNoFile) {
  const fs::path s = session();
  for (const std::string method : {"eigen-texture", "jpeg2000"}) {
    EncodeRun r = encode(s, "impossible_" + method, "--method " + method + " --ratio 100000", false);
    EXPECT_NE(r.rc, 0) << method;
    EXPECT_NE(r.log.find("impossible budget"), std::string::npos) << r.log;
    EXPECT_FALSE(fs::exists(r.file)) << method;
    EncodeRun p = encode(s, "paper_" + method, "--method " + method + " --storage paper --ratio 5", false);
    EXPECT_NE(p.rc, 0);
    EXPECT_NE(p.log.find("no paper storage"), std::string::npos) << p.log;
    EXPECT_FALSE(fs::exists(p.file));
    EncodeRun q = encode(s, "psnr_" + method, "--method " + method + " --psnr 30", false);
    EXPECT_NE(q.rc, 0);
    EXPECT_NE(q.log.find("--psnr"), std::string::npos) << q.log;
    EXPECT_NE(q.log.find("not supported"), std::string::npos) << q.log;
    EXPECT_FALSE(fs::exists(q.file));
  }
}

TEST(BaselineEncode, RdSweepMatchesEveryMethodsSize) {
  const fs::path s = session();
  const fs::path json = s.parent_path() / "rd.json";
  std::string log;
  ASSERT_EQ(run(bin("wtex-rd").string() + " " + s.string() + " --methods all --ratios 8,16 --json " + json.string(), &log), 0)
      << log;
  const nlohmann::json rd = read_json(json);
  std::set<std::string> methods;
  for (const auto& p : rd["points"]) {
    methods.insert(p["method"].get<std::string>());
    ASSERT_TRUE(p["reached"].get<bool>()) << p.dump();
    const double target = rd["raw_bytes"].get<double>() / p["target_ratio"].get<double>();
    if (p["method"] != "model-only") {
      EXPECT_NEAR(p["bytes"].get<double>() / target, 1.0, 0.03) << p.dump();
    }
  }
  EXPECT_EQ(methods, (std::set<std::string>{"wavelet-texture", "image-based", "model-only", "eigen-texture", "jpeg2000"}));
}
