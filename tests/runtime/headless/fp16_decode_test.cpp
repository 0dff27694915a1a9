// --precision fp16: the GPU decode of half-packed entries against
//  - the CPU reference decode of a copy whose coefficients are rounded to
//    half the same way (common/container/float16.h): the same inputs in float32
//    arithmetic, so a tight 1e-6 absolute (measured 3e-8 with a peak of 0.14);
//  - the CPU fp32 decode of the original: the half rounding itself, a
//    stated looser tolerance (below);
// and the binary16 conversion on its own. The overflow case (a 1e6
// coefficient) is in tests/stability/float16.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "runtime/cpu_reference_renderer.h"
#include "common/container/float16.h"
#include "runtime_test_util.h"

namespace {
using namespace wtex::runtime;
using namespace wtex::container;  // float16_bits, float16_rounded_coefficients

TEST(Float16Bits, KnownValuesAndRounding) {
  EXPECT_EQ(float16_bits(1.0f), 0x3C00);
  EXPECT_EQ(float16_bits(-2.0f), 0xC000);
  EXPECT_EQ(float16_bits(0.0f), 0x0000);
  EXPECT_EQ(float16_bits(-0.0f), 0x8000);
  EXPECT_EQ(float16_bits(65504.0f), 0x7BFF);
  EXPECT_EQ(float16_bits(std::ldexp(1.0f, -14)), 0x0400);  // smallest normal
  EXPECT_EQ(float16_bits(std::ldexp(1.0f, -24)), 0x0001);  // smallest subnormal
  EXPECT_EQ(float16_bits(std::ldexp(1.0f, -25)), 0x0000);  // half-way to 0: ties to even
  EXPECT_EQ(float16_bits(std::ldexp(3.0f, -25)), 0x0002);  // 1.5 ulp: ties to even (up)
  EXPECT_EQ(float16_bits(1.0f + std::ldexp(1.0f, -11)), 0x3C00);  // half-way: even (down)
  EXPECT_EQ(float16_bits(1.0f + std::ldexp(3.0f, -11)), 0x3C02);  // half-way: even (up)
  EXPECT_EQ(float16_bits(1023.75f), 0x6400);  // half-way between 1023.5 (odd) and 1024: up, with a carry
  bool clamped = false;
  EXPECT_EQ(float16_bits(65519.0f, &clamped), 0x7BFF);
  EXPECT_FALSE(clamped) << "65519 rounds to 65504 under IEEE rounding, no clamp";
  EXPECT_EQ(float16_bits(65520.0f, &clamped), 0x7BFF);
  EXPECT_TRUE(clamped);
  clamped = false;
  EXPECT_EQ(float16_bits(-1e6f, &clamped), 0xFBFF);
  EXPECT_TRUE(clamped);
  clamped = false;
  EXPECT_EQ(float16_bits(INFINITY, &clamped), 0x7BFF);
  EXPECT_TRUE(clamped);
  EXPECT_TRUE(std::isnan(float16_value(float16_bits(NAN))));
}

TEST(Float16Bits, EveryFiniteHalfRoundTrips) {
  for (uint32_t h = 0; h < 0x10000; ++h) {
    if (((h >> 10) & 0x1F) == 0x1F) continue;  // Inf / NaN
    const float v = float16_value(uint16_t(h));
    bool clamped = false;
    ASSERT_EQ(float16_bits(v, &clamped), h) << "half 0x" << std::hex << h << " = " << v;
    ASSERT_FALSE(clamped);
    // Half-way to the next half up (same sign) rounds to the even of the two.
    if ((h & 0x7FFF) < 0x7BFF) {
      const float next = float16_value(uint16_t(h + 1));
      const float mid = 0.5f * (v + next);  // exact in float (half has 11 bits)
      const uint32_t even = (h & 1u) ? h + 1 : h;
      ASSERT_EQ(float16_bits(mid), even) << "between 0x" << std::hex << h << " and 0x" << h + 1;
    }
  }
}

struct AtlasError {
  double max_err = 0, max_abs = 0;
};

AtlasError compare(const std::vector<float>& gpu, const std::vector<float>& cpu) {
  AtlasError e;
  EXPECT_EQ(gpu.size(), cpu.size());
  for (size_t i = 0; i < cpu.size() && i < gpu.size(); ++i) {
    EXPECT_TRUE(std::isfinite(gpu[i]));
    e.max_err = std::max(e.max_err, double(std::abs(gpu[i] - cpu[i])));
    e.max_abs = std::max(e.max_abs, double(std::abs(cpu[i])));
  }
  return e;
}

// Both builds of patch_decode.comp: the unrolled one (3 levels) and the
// loop one (2 levels); the fp16 contraction is shared code before either.
class Fp16Decode : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    ctx = runtime_test::test_context();
    ViewerOptions o = runtime_test::test_options();
    ViewerBenchOptions b;
    o.cull_back_faces = false;  // the whole atlas is compared
    o.precision = DecodePrecision::Fp16;
    const auto path = runtime_test::sphere_container(GetParam());
    auto v = Viewer::open(*ctx, path, o, b);
    ASSERT_TRUE(v.ok()) << v.error().message();
    viewer = std::move(v.value());
    ASSERT_EQ(viewer->decode_path(), GetParam() == "separable" ? "separable (unrolled, grouped, fp16)"
                                                               : "separable (loop, grouped, fp16)");
    EXPECT_EQ(viewer->fp16_clamped(), 0u);
    // The CPU side of the tight comparison: the same coefficients, rounded to half.
    Float16Rounding stats;
    half_path = runtime_test::scratch() / ("sphere_half_rounded_" + GetParam() + ".wtex");
    runtime_test::write_with_coefficients(viewer->container(),
                                          float16_rounded_coefficients(*viewer->container().coefficients, &stats),
                                          half_path);
    EXPECT_GT(stats.coefficients, 10000u);
    EXPECT_EQ(stats.clamped, 0u);
    auto h = wtex::container::read_container(half_path);
    ASSERT_TRUE(h.ok()) << h.error().message();
    half = std::move(h.value());
  }
  void TearDown() override {
    if (viewer) {
      EXPECT_EQ(viewer->context().validation_faults(), 0u);
    }
  }
  std::vector<float> gpu_atlas(const std::vector<wtex::decode::GridWeight>& weights) {
    ViewSetup s = setup_view(viewer->container(), ViewRequest{0u, {}, {}, {}, 32, 32}).value();
    s.weights = weights;
    auto t = viewer->render(s);
    EXPECT_TRUE(t.ok() && t->decoded);
    return viewer->read_residual_atlas().value();
  }
  std::unique_ptr<Context> ctx;  // before the viewer: it outlives it
  std::unique_ptr<Viewer> viewer;
  std::filesystem::path half_path;
  wtex::container::Container half;
};

TEST_P(Fp16Decode, MatchesCpuDecodeOfHalfRoundedCoefficients) {
  const auto& axes = viewer->container().metadata.sampling_axes;
  std::vector<std::vector<wtex::decode::GridWeight>> views = {{{0u, 1.0f}}, {{13u, 1.0f}}};
  views.push_back(wtex::decode::interpolation_weights(axes, {123.4}).value());
  for (const auto& w : views) {
    auto cpu = decode_residual_atlas_cpu(half.view(), w, 1.0);
    ASSERT_TRUE(cpu.ok()) << cpu.error().message();
    const AtlasError e = compare(gpu_atlas(w), cpu.value());
    std::printf("[ fp16 ] vs half-rounded CPU decode: max |err| %.3g (atlas peak %.3g)\n", e.max_err, e.max_abs);
    EXPECT_LE(e.max_err, 1e-6);
    EXPECT_GT(e.max_abs, 1e-3) << "the residual is not trivially zero";
  }
}

// Against the fp32 decode the error is the rounding of every coefficient
// to half: at most 2^-11 of its magnitude (relative spacing 2^-10, round to
// nearest), carried through the linear inverse. Stated tolerance: 1e-3 of
// the atlas peak (the measured worst is printed; about 2e-4 of the peak on
// this sphere). It must also be non-zero: the half path really rounds.
TEST_P(Fp16Decode, WithinHalfRoundingOfTheFp32Decode) {
  const auto& axes = viewer->container().metadata.sampling_axes;
  for (const auto& w : {std::vector<wtex::decode::GridWeight>{{5u, 1.0f}},
                        wtex::decode::interpolation_weights(axes, {355.0}).value()}) {
    auto cpu = decode_residual_atlas_cpu(viewer->container(), w, 1.0);
    ASSERT_TRUE(cpu.ok()) << cpu.error().message();
    const AtlasError e = compare(gpu_atlas(w), cpu.value());
    std::printf("[ fp16 ] vs fp32 CPU decode: max |err| %.3g = %.3g of the atlas peak %.3g\n", e.max_err,
                e.max_abs > 0 ? e.max_err / e.max_abs : 0.0, e.max_abs);  // peak > 0 asserted below
    EXPECT_GT(e.max_abs, 1e-3);
    EXPECT_LE(e.max_err, 1e-3 * e.max_abs);
    EXPECT_GT(e.max_err, 1e-7) << "no rounding visible: is the fp16 path running?";
  }
}

INSTANTIATE_TEST_SUITE_P(PatchShaders, Fp16Decode, ::testing::Values("separable", "separable_l2"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

TEST(Fp16DecodeOptions, MallatContainerIsRefusedNotDecodedInFp32) {
  auto ctx = runtime_test::test_context();
  ViewerOptions o = runtime_test::test_options();
  ViewerBenchOptions b;
  o.precision = DecodePrecision::Fp16;
  auto v = Viewer::open(*ctx, runtime_test::sphere_container("mallat"), o, b);
  ASSERT_FALSE(v.ok());
  EXPECT_NE(v.error().message().find("fp16"), std::string::npos) << v.error().message();
  EXPECT_FALSE(parse_decode_precision("fp8").ok());
  EXPECT_EQ(parse_decode_precision("fp16").value(), DecodePrecision::Fp16);
}

}  // namespace
