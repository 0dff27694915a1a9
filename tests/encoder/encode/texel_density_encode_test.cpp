// `wtex-encode --texel-density auto` end to end: the container it writes has
// faces of several patch sides, and wtex-eval's independent CPU decode (one
// decoder per side) scores it as the encoder measured it.
#include <gtest/gtest.h>

#include <set>

#include "common/container/container_reader.h"
#include "encode_test_util.h"

using namespace encode_test;

namespace {

struct Encoded {
  int rc = -1;
  std::string log;
  fs::path file;
  nlohmann::json report;
};

Encoded encode(const fs::path& session, const std::string& name, const std::string& flags) {
  Encoded e;
  const fs::path dir = session.parent_path();
  e.file = dir / (name + ".wtex");
  const fs::path timings = dir / (name + ".enc.json");
  e.rc = run(bin("wtex-encode").string() + " " + session.string() + " -o " + e.file.string() + " -q --force --timings " +
                 timings.string() + " " + flags,
             &e.log);
  if (e.rc == 0) e.report = read_json(timings);
  return e;
}

nlohmann::json eval(const fs::path& session, const Encoded& e) {
  const fs::path json = e.file.string() + ".eval.json";
  std::string log;
  EXPECT_EQ(run(bin("wtex-eval").string() + " " + e.file.string() + " " + session.string() + " --force --json " +
                    json.string(),
                &log),
            0)
      << log;
  return read_json(json);
}

std::set<uint32_t> patch_sides(const fs::path& file) {
  auto c = wtex::container::read_container(file);
  EXPECT_TRUE(c.ok()) << (c.ok() ? "" : c.error().message());
  std::set<uint32_t> sides;
  if (!c.ok()) return sides;
  for (size_t f = 0; f < c->view().atlas.face_count(); ++f) sides.insert(c->view().atlas.side(f));
  return sides;
}

}  // namespace

TEST(TexelDensityEncode, AutoWritesMixedSidesThatTheIndependentDecodeScoresAsMeasured) {
  const fs::path s = simulated_session("sphere", sphere_scene());
  struct Case {
    std::string name, flags;
  };
  const std::vector<Case> cases = {
      {"auto-compact", "--ratio 8"},
      {"auto-paper", "--storage paper --ratio 3"},
      {"auto-mallat", "--decomposition mallat --ratio 8"},
      {"auto-image-based", "--method image-based --ratio 4"},
      {"auto-model-only", "--method model-only"},
  };
  for (const Case& c : cases) {
    // One texel per pixel: the sides stay mixed at half the default's
    // samples, which keeps these five encodes' time under the sanitizers.
    const Encoded e = encode(s, c.name, "--texel-density auto --texels-per-pixel 1 " + c.flags);
    ASSERT_EQ(e.rc, 0) << c.name << ": " << e.log;
    // The sphere's faces near the silhouette cover fewer pixels than those
    // facing a camera: more than one side.
    const std::set<uint32_t> sides = patch_sides(e.file);
    EXPECT_GE(sides.size(), 2u) << c.name;
    const nlohmann::json v = eval(s, e);
    EXPECT_NEAR(v["psnr_db"].get<double>(), e.report["psnr_texel_db"].get<double>(), 0.01) << c.name;
    EXPECT_EQ(v["valid_samples"].get<uint64_t>(), e.report["valid_samples"].get<uint64_t>()) << c.name;
    EXPECT_EQ(v["bytes"].get<uint64_t>(), e.report["container_bytes"].get<uint64_t>()) << c.name;
    EXPECT_GT(v["psnr_image_db"].get<double>(), 20.0) << c.name;  // the render follows each face's own patch
  }
}

TEST(TexelDensityEncode, AutoFollowsThePixelsNotTheFaceCount) {
  // The same sphere photographed at 160 and at 64 pixels: 6.25x fewer pixels.
  const fs::path fine = simulated_session("sphere", sphere_scene());
  nlohmann::json small_scene = sphere_scene();
  small_scene["camera"]["width"] = 64;
  small_scene["camera"]["height"] = 64;
  const fs::path coarse = simulated_session("sphere-64px", small_scene);
  auto samples = [](const fs::path& session, const std::string& name, const std::string& flags) {
    const Encoded e = encode(session, name, flags + " --method model-only --ratio 2");
    EXPECT_EQ(e.rc, 0) << name << ": " << e.log;
    return e.rc == 0 ? e.report["valid_samples"].get<double>() : 1.0;
  };
  const double fixed_ratio = samples(fine, "fixed-fine", "-m 8") / samples(coarse, "fixed-coarse", "-m 8");
  const double auto_ratio =
      samples(fine, "auto-fine", "--texel-density auto") / samples(coarse, "auto-coarse", "--texel-density auto");
  // A fixed side samples every texel whatever the pixels; auto's texels
  // follow the pixels each face covers.
  EXPECT_LT(fixed_ratio, 1.5);
  EXPECT_GT(auto_ratio, 3.0);
  // Four used texels per pixel against one: about four times the samples
  // (each side a power of two, so not exactly).
  const double density_ratio = samples(fine, "auto-4", "--texel-density auto --texels-per-pixel 4") /
                               samples(fine, "auto-1", "--texel-density auto --texels-per-pixel 1");
  EXPECT_GT(density_ratio, 2.0);
  EXPECT_LT(density_ratio, 8.0);
}

TEST(TexelDensityEncode, BaselinesOfOneSideAndConflictingOptionsAreRefusedByName) {
  const fs::path s = simulated_session("sphere", sphere_scene());
  for (const std::string method : {"eigen-texture", "jpeg2000"}) {
    const Encoded e = encode(s, "refused-" + method, "--texel-density auto --method " + method);
    EXPECT_NE(e.rc, 0) << method;
    EXPECT_NE(e.log.find("--texel-density auto"), std::string::npos) << e.log;
    EXPECT_FALSE(fs::exists(e.file)) << method;
  }
  const Encoded both = encode(s, "both", "--texel-density auto -m 8");
  EXPECT_NE(both.rc, 0);
  EXPECT_NE(both.log.find("--patch-size"), std::string::npos) << both.log;
  const Encoded fixed_density = encode(s, "fixed-density", "--texel-density fixed --texels-per-pixel 2");
  EXPECT_NE(fixed_density.rc, 0);
  EXPECT_NE(fixed_density.log.find("--texels-per-pixel applies to --texel-density auto"), std::string::npos)
      << fixed_density.log;
  EXPECT_FALSE(fs::exists(fixed_density.file));
  const Encoded outside = encode(s, "outside", "--texel-density auto --texels-per-pixel 0");
  EXPECT_NE(outside.rc, 0);
  EXPECT_NE(outside.log.find("--texels-per-pixel"), std::string::npos) << outside.log;
  const Encoded unknown = encode(s, "unknown", "--texel-density dense");
  EXPECT_NE(unknown.rc, 0);
  EXPECT_NE(unknown.log.find("dense"), std::string::npos) << unknown.log;
}
