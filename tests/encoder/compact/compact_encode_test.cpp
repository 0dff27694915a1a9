// wtex-encode --storage compact end to end on a small simulated session:
// it reaches ratios paper storage cannot, lands on the byte target, and the
// independent decoder in wtex-eval scores the file as the encoder did.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>

#include "common/container/container_reader.h"
#include "encode_test_util.h"

using namespace encode_test;

namespace {

struct EncodeRun {
  int rc = 0;
  std::string log;
  nlohmann::json encode, eval;
};

EncodeRun encode(const fs::path& session, const std::string& name, const std::string& flags, bool evaluate) {
  EncodeRun r;
  const fs::path dir = session.parent_path();
  const fs::path out = dir / (name + ".wtex");
  r.rc = run(bin("wtex-encode").string() + " " + session.string() + " -o " + out.string() + " -q --timings " +
                 (dir / (name + ".enc.json")).string() + " " + flags,
             &r.log);
  if (r.rc != 0) return r;
  r.encode = read_json(dir / (name + ".enc.json"));
  if (evaluate) {
    std::string log;
    EXPECT_EQ(run(bin("wtex-eval").string() + " " + out.string() + " " + session.string() + " --json " +
                      (dir / (name + ".eval.json")).string(),
                  &log),
              0)
        << log;
    r.eval = read_json(dir / (name + ".eval.json"));
  }
  return r;
}

// The highest ratio paper storage can reach, from its refusal of a huge one.
double paper_ratio_limit(const fs::path& session) {
  EncodeRun r = encode(session, "paper_limit", "--storage paper --ratio 100000", false);
  EXPECT_NE(r.rc, 0);
  std::smatch m;
  const std::regex re("highest reachable ratio ([0-9.]+):1");
  EXPECT_TRUE(std::regex_search(r.log, m, re)) << r.log;
  return m.size() > 1 ? std::stod(m[1].str()) : 0.0;
}

}  // namespace

TEST(CompactEncode, ReachesARatioPaperStorageCannotWithinThreePercent) {
  const fs::path s = simulated_session("sphere", sphere_scene());
  const double limit = paper_ratio_limit(s);
  ASSERT_GT(limit, 1.0);
  const double ratio = 2.0 * limit;
  // Paper storage refuses it...
  EncodeRun paper = encode(s, "paper_2x", "--storage paper --ratio " + std::to_string(ratio), false);
  EXPECT_NE(paper.rc, 0);
  EXPECT_NE(paper.log.find("impossible budget"), std::string::npos) << paper.log;
  // ...compact storage (the default) meets it.
  for (const std::string method : {"wavelet-texture", "image-based", "model-only"}) {
    EncodeRun c = encode(s, "compact_" + method, "--method " + method + " --ratio " + std::to_string(ratio), true);
    ASSERT_EQ(c.rc, 0) << c.log;
    EXPECT_EQ(c.encode["storage"], "compact");
    const double target = c.encode["raw_bytes"].get<double>() / ratio;
    const double fill = c.encode["container_bytes"].get<double>() / target;
    if (method == "model-only") {
      // Without a residual only the albedo step sets the size; on this small
      // sphere even a near-lossless albedo stays below the budget.
      EXPECT_LE(fill, 1.03);
      EXPECT_GT(fill, 0.3);
    } else {
      EXPECT_NEAR(fill, 1.0, 0.03) << method;
    }
    EXPECT_NEAR(c.eval["psnr_db"].get<double>(), c.encode["psnr_texel_db"].get<double>(), 0.01) << method;
    EXPECT_EQ(c.eval["bytes"].get<uint64_t>(), c.encode["container_bytes"].get<uint64_t>()) << method;
    std::printf("%s at %.1f:1 (paper limit %.1f:1): %.2f dB\n", method.c_str(), ratio, limit,
                c.encode["psnr_texel_db"].get<double>());
  }
}

TEST(CompactEncode, CompactBeatsPaperAtTheSameRatio) {
  const fs::path s = simulated_session("sphere", sphere_scene());
  const double ratio = 0.8 * paper_ratio_limit(s);
  EncodeRun paper = encode(s, "paper_same", "--storage paper --ratio " + std::to_string(ratio), false);
  ASSERT_EQ(paper.rc, 0) << paper.log;
  EncodeRun compact = encode(s, "compact_same", "--ratio " + std::to_string(ratio), false);
  ASSERT_EQ(compact.rc, 0) << compact.log;
  EXPECT_GT(compact.encode["psnr_texel_db"].get<double>(), paper.encode["psnr_texel_db"].get<double>());
}

// The target sits above what the model alone gives on this sphere (about
// 47 dB), so the residual has to make up the difference.
TEST(CompactEncode, PsnrTargetIsMetWithinTolerance) {
  const fs::path s = simulated_session("sphere", sphere_scene());
  EncodeRun model = encode(s, "compact_psnr_model", "--method model-only --albedo-step 0.00392157", false);
  ASSERT_EQ(model.rc, 0) << model.log;
  const double target = std::ceil(model.encode["psnr_texel_db"].get<double>()) + 3.0;
  EncodeRun c = encode(s, "compact_psnr", "--psnr " + std::to_string(target), true);
  ASSERT_EQ(c.rc, 0) << c.log;
  const double psnr = c.encode["psnr_texel_db"].get<double>();
  EXPECT_GE(psnr, target);
  EXPECT_LE(psnr, target + 0.3);
  EXPECT_NEAR(c.eval["psnr_db"].get<double>(), psnr, 0.01);
}

TEST(CompactEncode, CoefficientCountIsKept) {
  const fs::path s = simulated_session("sphere", sphere_scene());
  EncodeRun c = encode(s, "compact_count", "--coefficients 700", false);
  ASSERT_EQ(c.rc, 0) << c.log;
  EXPECT_EQ(c.encode["coefficients_kept"].get<uint64_t>(), 700u);
  auto file = wtex::container::read_container(s.parent_path() / "compact_count.wtex");
  ASSERT_TRUE(file.ok()) << file.error().message();
  ASSERT_TRUE((*file)->coefficients.has_value());
  EXPECT_EQ((*file)->coefficients->encoding(), wtex::container::EntryEncoding::ContextCoded);
  EXPECT_EQ((*file)->coefficients->entry_count(), 700u);
  ASSERT_TRUE((*file)->diffuse.has_value());
  EXPECT_EQ((*file)->diffuse->codec, wtex::container::DiffuseCodec::Coded);
}

// --coefficient-coder zstd keeps the earlier entropy coder for comparisons:
// the same coefficients, read back alike, in more bytes than the default.
TEST(CompactEncode, CoefficientCoderZstdWritesTheSameCoefficientsInMoreBytes) {
  const fs::path s = simulated_session("sphere", sphere_scene());
  EncodeRun context = encode(s, "coder_context", "--coefficients 700", true);
  EncodeRun zstd = encode(s, "coder_zstd", "--coefficients 700 --coefficient-coder zstd", true);
  ASSERT_EQ(context.rc, 0) << context.log;
  ASSERT_EQ(zstd.rc, 0) << zstd.log;
  auto a = wtex::container::read_container(s.parent_path() / "coder_context.wtex");
  auto b = wtex::container::read_container(s.parent_path() / "coder_zstd.wtex");
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ((*b)->coefficients->encoding(), wtex::container::EntryEncoding::Compact);
  EXPECT_EQ((*a)->coefficients->entry_bytes().size(), (*b)->coefficients->entry_bytes().size());
  EXPECT_TRUE(std::ranges::equal((*a)->coefficients->entry_bytes(), (*b)->coefficients->entry_bytes()));
  EXPECT_LT((*a)->coefficients->stored_bytes(), (*b)->coefficients->stored_bytes());
  EXPECT_NEAR(context.eval["psnr_db"].get<double>(), zstd.eval["psnr_db"].get<double>(), 1e-9);
  EncodeRun bad = encode(s, "coder_bad", "--coefficients 700 --coefficient-coder lzma", false);
  EXPECT_NE(bad.rc, 0);
  EXPECT_NE(bad.log.find("--coefficient-coder"), std::string::npos) << bad.log;
}
