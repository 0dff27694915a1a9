// The GPU decode at any point of an n-D sampling grid (--at) against the
// CPU point decoder (common/decode/point_decoder.h: per axis the 1-D
// synthesis rows blended at the position, their product per entry) within
// 1e-4, on 1-, 2- and 3-axis containers, at grid points, between them, past
// a periodic axis's last value (wrap) and outside an open axis (clamp), with
// validation on. The containers are the small sphere's mesh and atlas with
// random separable coefficients over the axes: small enough for CI.
#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "common/container/container_reader.h"
#include "common/container/container_writer.h"
#include "runtime/cpu_reference_renderer.h"
#include "runtime/viewer_bench_options.h"
#include "runtime_test_util.h"

namespace {
using namespace wtex::runtime;
namespace wc = wtex::container;
namespace fs = std::filesystem;

struct TestAxis {
  wc::SamplingAxis meta;
  wc::CoefficientAxis coefficients;
};

// A periodic 6-step turntable (view), an open 5-value light zenith padded
// to 6, a periodic 4-step light azimuth.
std::vector<TestAxis> test_axes(size_t n) {
  using wc::AxisRole;
  using wc::PaddingMode;
  using wc::WaveletId;
  std::vector<TestAxis> all = {
      {{"turntable_deg", "deg", true, {0, 60, 120, 180, 240, 300}, AxisRole::View},
       {6, 6, 1, WaveletId::Db2, true, PaddingMode::None}},
      {{"light_zenith", "deg", false, {10, 30, 50, 70, 80}, AxisRole::Light},
       {6, 5, 1, WaveletId::Db2, false, PaddingMode::Zero}},
      {{"light_azimuth", "deg", true, {0, 90, 180, 270}, AxisRole::Light},
       {4, 4, 1, WaveletId::Db2, true, PaddingMode::None}}};
  all.resize(n);
  return all;
}

// `per_block` random entries (fixed seed) per block of the sphere's blocks,
// stored largest first as the encoder writes them.
wc::CoefficientSet random_coefficients(const wc::CoefficientsView& like, const std::vector<TestAxis>& axes,
                                       uint32_t per_block) {
  wc::CoefficientSet set;
  set.encoding = wc::EntryEncoding::Float32;
  set.channels = like.channels();
  set.decomposition = wc::BlockDecomposition::Separable;
  set.axes = {like.axes()[0], like.axes()[1]};
  uint32_t samples = 1;
  for (const TestAxis& a : axes) {
    set.axes.push_back(a.coefficients);
    samples *= a.coefficients.length;
  }
  const auto layout = wc::make_index_layout(set.axes).value();
  const uint32_t mx = set.axes[0].length, my = set.axes[1].length;
  std::mt19937 rng(11);
  std::uniform_int_distribution<uint32_t> pos(0, mx * my * samples - 1);
  std::normal_distribution<float> val(0.0f, 0.05f);
  for (size_t b = 0; b < like.block_count(); ++b) {
    wc::CoefficientBlock block;
    block.face = like.block(b).face;
    block.channel = like.block(b).channel;
    std::set<uint32_t> used;
    while (used.size() < per_block) used.insert(pos(rng));
    std::vector<std::pair<float, uint32_t>> entries;
    for (uint32_t p : used) {
      const uint32_t s = p % samples, xy = p / samples;
      entries.emplace_back(val(rng), wc::pack_index(layout, xy / my, xy % my, s));
    }
    std::sort(entries.begin(), entries.end(),
              [](const auto& a, const auto& b) { return std::abs(a.first) > std::abs(b.first); });
    for (const auto& [v, i] : entries) {
      block.values.push_back(v);
      block.indices.push_back(i);
    }
    set.blocks.push_back(std::move(block));
  }
  return set;
}

fs::path container_with_axes(size_t n) {
  const fs::path out = runtime_test::scratch() / ("point_decode_" + std::to_string(n) + "axes.wtex");
  if (fs::exists(out)) return out;
  auto c = wc::read_container(runtime_test::sphere_container("separable"));
  if (!c.ok()) throw std::runtime_error(c.error().message());
  const wc::ContainerView& v = c->view();
  const std::vector<TestAxis> axes = test_axes(n);
  wc::ContainerContents cc;
  cc.metadata = v.metadata;
  cc.metadata.sampling_axes.clear();
  for (const TestAxis& a : axes) cc.metadata.sampling_axes.push_back(a.meta);
  cc.mesh = v.mesh;
  cc.atlas = v.atlas;
  cc.diffuse = v.diffuse;
  cc.specular = v.specular;
  cc.coefficients = random_coefficients(*v.coefficients, axes, 24);
  auto st = wc::write_container(out, cc);
  if (!st) throw std::runtime_error(out.string() + ": " + st.error().message());
  return out;
}

// Renders at `at` (every axis named) and compares the GPU atlas with the
// point decoder's; returns the largest difference (and the atlas's peak).
double gpu_cpu_difference(Viewer& v, const wtex::decode::AxisPositions& at, double budget, double* peak_out = nullptr) {
  ViewRequest req{0u, {}, {}, {}, 32, 32};
  req.at = at;
  auto s = setup_view(v.container(), req);
  EXPECT_TRUE(s.ok()) << s.error().message();
  if (!s.ok()) return 1e9;
  for (size_t a = 0; a < at.size(); ++a) EXPECT_EQ(s->axis_positions[a], at[a].second);
  EXPECT_TRUE(v.set_budget(budget).ok());
  auto t = v.render(s.value());
  EXPECT_TRUE(t.ok()) << t.error().message();
  auto gpu = v.read_residual_atlas();
  auto cpu = decode_residual_atlas_at_point_cpu(v.container(), s->axis_positions, budget);
  EXPECT_TRUE(gpu.ok() && cpu.ok());
  if (!gpu.ok() || !cpu.ok() || gpu->size() != cpu->size()) return 1e9;
  double worst = 0, peak = 0;
  for (size_t i = 0; i < cpu->size(); ++i) {
    worst = std::max(worst, double(std::abs(gpu.value()[i] - cpu.value()[i])));
    peak = std::max(peak, double(std::abs(cpu.value()[i])));
  }
  EXPECT_GT(peak, 1e-3) << "the residual is not trivially zero";
  if (peak_out) *peak_out = peak;
  return worst;
}

class PointDecode : public ::testing::TestWithParam<size_t> {};

TEST_P(PointDecode, GpuAgreesWithCpuPointDecoderOnAndBetweenGridPoints) {
  const size_t n = GetParam();
  auto ctx = runtime_test::test_context();
  ViewerOptions o = runtime_test::test_options();
  o.cull_back_faces = false;  // the whole atlas is compared
  auto v = Viewer::open(*ctx, container_with_axes(n), o);
  ASSERT_TRUE(v.ok()) << v.error().message();
  // On grid points, between them, wrapping (330 lies between 300 and 0;
  // 315 between 270 and 0) and clamped (5 and 85 are outside 10..80).
  const std::vector<std::vector<double>> points = {
      {120, 50, 90}, {300, 80, 270}, {37, 23.5, 41}, {330, 5, 315}, {-15, 85, 180}, {199, 71, 359}};
  const std::vector<std::string> names = {"turntable_deg", "light_zenith", "light_azimuth"};
  for (const auto& p : points)
    for (double budget : {1.0, 0.4}) {
      wtex::decode::AxisPositions at;
      for (size_t a = 0; a < n; ++a) at.emplace_back(names[a], p[a]);
      EXPECT_LE(gpu_cpu_difference(*v.value(), at, budget), 1e-4)
          << n << " axes at (" << p[0] << ", " << p[1] << ", " << p[2] << "), budget " << budget;
    }
  EXPECT_EQ(ctx->validation_faults(), 0u);
}

// The 3-axis container through the decode's other paths: the grouped
// entries split across five storage bindings (within 1e-4), and fp16
// entries (within the half rounding: 1e-3 of the atlas peak, as
// Fp16Decode.WithinHalfRoundingOfTheFp32Decode allows).
TEST(PointDecodePaths, SplitBindingsAndFp16EntriesAgreeAtInBetweenPoints) {
  auto ctx = runtime_test::test_context();
  const fs::path path = container_with_axes(3);
  auto c = wc::read_container(path);
  ASSERT_TRUE(c.ok());
  const uint64_t split_bytes = c->view().coefficients->entry_count() / 5 * 8;
  const wtex::decode::AxisPositions at = {{"turntable_deg", 330}, {"light_zenith", 23.5}, {"light_azimuth", 315}};
  for (bool fp16 : {false, true}) {
    ViewerOptions o = runtime_test::test_options();
    o.cull_back_faces = false;
    ViewerBenchOptions b;
    if (fp16) o.precision = DecodePrecision::Fp16;
    else b.coefficient_binding_bytes = split_bytes;
    auto v = Viewer::open(*ctx, path, o, b);
    ASSERT_TRUE(v.ok()) << v.error().message();
    if (!fp16) {
      EXPECT_NE(v.value()->decode_path().find("bindings"), std::string::npos) << v.value()->decode_path();
    }
    double peak = 0;
    const double err = gpu_cpu_difference(*v.value(), at, 1.0, &peak);
    EXPECT_LE(err, fp16 ? 1e-3 * peak : 1e-4) << (fp16 ? "fp16" : "split");
  }
  EXPECT_EQ(ctx->validation_faults(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Axes, PointDecode, ::testing::Values(size_t(1), size_t(2), size_t(3)),
                         [](const auto& info) { return std::to_string(info.param) + "axes"; });

}  // namespace
