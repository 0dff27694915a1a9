// Float16 decode overflow (issue 8, "Quantization and storage"): a block
// whose largest coefficient is 1e6, far beyond binary16's 65504, decoded by
// the GPU with --precision fp16. It must decode finite (never Inf), with the
// coefficient clamped to ±65504 (the decode equals the CPU decode of the
// clamped value) and flagged: fp16_clamped in the viewer, in --timings and a
// warning on stderr. The fp32 path decodes the same block unclamped.
#include <algorithm>
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "runtime/cpu_reference_renderer.h"
#include "common/container/float16.h"
#include "runtime_test_util.h"

namespace {
using namespace wtex::runtime;
using namespace wtex::container;  // float16_bits, float16_rounded_coefficients
namespace fs = std::filesystem;

constexpr float kHuge = 1e6f;
// Captured views decoded (the atlases concatenated): the huge coefficient's
// synthesis row is non-zero at some of them, whatever its sample index.
constexpr uint32_t kViews[] = {0, 4, 9, 13, 18, 22, 27, 31};

// The sphere container with the largest coefficient of its first non-empty
// block set to ±1e6 (it stays the block's first entry, so every budget keeps it).
fs::path huge_container() {
  const fs::path out = runtime_test::scratch() / "sphere_huge_coefficient.wtex";
  if (fs::exists(out)) return out;
  auto c = wtex::container::read_container(runtime_test::sphere_container("separable"));
  if (!c) throw std::runtime_error(c.error().message());
  wtex::container::CoefficientSet set = runtime_test::dequantized_coefficients(*c->view().coefficients);
  auto block = std::find_if(set.blocks.begin(), set.blocks.end(), [](const auto& b) { return !b.values.empty(); });
  if (block == set.blocks.end()) throw std::runtime_error("the sphere container has no coefficients");
  block->values[0] = std::copysign(kHuge, block->values[0]);
  runtime_test::write_with_coefficients(c->view(), std::move(set), out);
  return out;
}

struct Decoded {
  std::vector<float> atlas;
  uint64_t clamped = 0;
};

Decoded decode_gpu(const fs::path& path, DecodePrecision precision) {
  auto ctx = runtime_test::test_context();
  ViewerOptions o = runtime_test::test_options();
  ViewerBenchOptions b;
  o.cull_back_faces = false;
  o.precision = precision;
  auto v = Viewer::open(*ctx, path, o, b);
  EXPECT_TRUE(v.ok()) << v.error().message();
  if (!v) return {};
  Decoded d;
  d.clamped = v.value()->fp16_clamped();
  for (uint32_t g : kViews) {
    ViewSetup s = setup_view(v.value()->container(), ViewRequest{g, {}, {}, {}, 32, 32}).value();
    EXPECT_TRUE(v.value()->render(s).ok());
    const std::vector<float> a = v.value()->read_residual_atlas().value();
    d.atlas.insert(d.atlas.end(), a.begin(), a.end());
  }
  EXPECT_EQ(v.value()->context().validation_faults(), 0u);
  return d;
}

std::vector<float> decode_cpu(const fs::path& path) {
  auto c = wtex::container::read_container(path);
  EXPECT_TRUE(c.ok());
  std::vector<float> out;
  for (uint32_t g : kViews) {
    const ViewSetup s = setup_view(c->view(), ViewRequest{g, {}, {}, {}, 32, 32}).value();
    const std::vector<float> a = decode_residual_atlas_cpu(c->view(), s.weights, 1.0).value();
    out.insert(out.end(), a.begin(), a.end());
  }
  return out;
}

TEST(Float16Stability, OverflowingCoefficientIsClampedAndFlaggedNotInf) {
  const fs::path huge = huge_container();
  auto c = wtex::container::read_container(huge);
  ASSERT_TRUE(c.ok()) << c.error().message();
  const auto& cv = *c->view().coefficients;
  float largest = 0;
  for (size_t b = 0; b < cv.block_count(); ++b)
    if (cv.block(b).entry_count > 0) largest = std::max(largest, std::abs(cv.entry_value(cv.block(b), cv.block(b).first_entry)));
  ASSERT_EQ(largest, kHuge);

  // CPU reference of the clamp: the same container rounded to half.
  Float16Rounding stats;
  const fs::path clamped_path = runtime_test::scratch() / "sphere_huge_half.wtex";
  runtime_test::write_with_coefficients(c->view(), float16_rounded_coefficients(cv, &stats), clamped_path);
  EXPECT_EQ(stats.clamped, 1u);
  const std::vector<float> cpu_clamped = decode_cpu(clamped_path);
  const std::vector<float> cpu_exact = decode_cpu(huge);

  const Decoded half = decode_gpu(huge, DecodePrecision::Fp16);
  EXPECT_EQ(half.clamped, 1u) << "the clamp is flagged";
  ASSERT_EQ(half.atlas.size(), cpu_clamped.size());
  double peak = 0, err = 0, max_gap = 0;
  for (size_t i = 0; i < cpu_clamped.size(); ++i) {
    ASSERT_TRUE(std::isfinite(half.atlas[i])) << "texel " << i;
    peak = std::max(peak, double(std::abs(cpu_clamped[i])));
    // float32 decode of values up to ~1e4: relative 1e-6 plus the usual 1e-4.
    err = std::max(err, std::abs(double(half.atlas[i]) - cpu_clamped[i]) / (1e-4 + 1e-6 * std::abs(cpu_clamped[i])));
    max_gap = std::max(max_gap, std::abs(double(cpu_exact[i]) - cpu_clamped[i]));
  }
  EXPECT_LE(err, 1.0) << "GPU fp16 decode vs the CPU decode of the clamped coefficient";
  EXPECT_GT(peak, 1e3) << "the clamped coefficient dominates its patch";
  EXPECT_GT(max_gap, 1e3) << "clamping 1e6 to 65504 changes the decode";

  // fp32 keeps the 1e6: finite, not clamped, matches the exact CPU decode.
  const Decoded full = decode_gpu(huge, DecodePrecision::Fp32);
  EXPECT_EQ(full.clamped, 0u);
  double err32 = 0;
  for (size_t i = 0; i < cpu_exact.size(); ++i) {
    ASSERT_TRUE(std::isfinite(full.atlas[i]));
    err32 = std::max(err32, std::abs(double(full.atlas[i]) - cpu_exact[i]) / (1e-4 + 1e-6 * std::abs(cpu_exact[i])));
  }
  EXPECT_LE(err32, 1.0);
}

TEST(Float16Stability, WtexViewWarnsAndReportsTheClampInTimings) {
  const fs::path huge = huge_container();
  const fs::path dir = runtime_test::scratch() / "fp16_cli";
  fs::create_directories(dir);
  std::string log;
  const int rc = runtime_test::run(runtime_test::bin("wtex-view").string() + " " + huge.string() +
                                       " --headless --validation --precision fp16 --width 64 --height 64 --out " +
                                       (dir / "f.exr").string() + " --timings " + (dir / "t.json").string(),
                                   &log);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("clamped to +-65504"), std::string::npos) << log;
  std::ifstream in(dir / "t.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("fp16_clamped").get<uint64_t>(), 1u);
  EXPECT_EQ(j.at("precision").get<std::string>(), "fp16");
  EXPECT_EQ(j.at("validation_messages").get<uint32_t>(), 0u);
  // The same container in fp32: nothing to clamp.
  ASSERT_EQ(runtime_test::run(runtime_test::bin("wtex-view").string() + " " + huge.string() +
                                  " --headless --validation --width 64 --height 64 --out " + (dir / "g.exr").string() +
                                  " --timings " + (dir / "u.json").string(),
                              &log),
            0)
      << log;
  std::ifstream in32(dir / "u.json");
  EXPECT_EQ(nlohmann::json::parse(in32).at("fp16_clamped").get<uint64_t>(), 0u);
}

}  // namespace
