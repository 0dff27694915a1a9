// solve_coefficient_count, solve_psnr, paper_coefficients_for_ratio and
// bisect_albedo_step on inputs whose answer is known.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "encoder/budget/albedo_bisection.h"
#include "encoder/budget/coefficient_count.h"
#include "encoder/budget/psnr_search.h"
#include "tests/support/block_scene.h"

namespace wtex::encoder {
namespace {

const std::vector<float> kScales = {0.5f, 0.2f, 0.35f, 0.05f, 0.4f, 0.25f};

wavelet::MagnitudeHistogram histogram_of(const BlockScene& scene) {
  auto h = histogram_pass(scene.ctx);
  EXPECT_TRUE(h.ok()) << h.error().message();
  return h.value();
}

TEST(CoefficientCount, KeepsExactlyTheCountAskedFor) {
  BlockScene scene(kScales);
  const auto hist = histogram_of(scene);
  for (uint64_t keep : {uint64_t(1), uint64_t(37), uint64_t(500)}) {
    auto a = solve_coefficient_count(scene.ctx, hist, keep, CoefficientCoding{Quantization::Float32, 1.0});
    ASSERT_TRUE(a.ok()) << a.error().message();
    EXPECT_EQ(a->stats.kept, keep);
  }
}

TEST(CoefficientCount, MoreThanThereAreKeepsEveryNonzeroAndLosesNothing) {
  BlockScene scene(kScales);
  const auto hist = histogram_of(scene);
  auto a = solve_coefficient_count(scene.ctx, hist, hist.total_count() * 2, CoefficientCoding{Quantization::Float32, 1.0});
  ASSERT_TRUE(a.ok()) << a.error().message();
  EXPECT_LE(a->valid_squared_error, 1e-10 * a->valid_energy);
}

TEST(CoefficientCount, PaperRatioLeavesTheFixedBytesAndCountsEightBytesAnEntry) {
  auto n = paper_coefficients_for_ratio(8000, 2.0, 1000, "block table");
  ASSERT_TRUE(n.ok()) << n.error().message();
  EXPECT_EQ(n.value(), (4000u - 1000u) / kPaperEntryBytes);
  auto none = paper_coefficients_for_ratio(8000, 10.0, 1000, "block table");
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().code(), ErrorCode::InvalidArgument);
  EXPECT_NE(none.error().detail().find("impossible budget"), std::string::npos);
  EXPECT_NE(none.error().detail().find("block table alone take 1000 bytes"), std::string::npos);
  EXPECT_NE(none.error().detail().find("highest reachable ratio 8.000000:1"), std::string::npos);
}

TEST(PsnrSearch, LandsInsideTheToleranceBand) {
  // A third of the tensor is filled, not measured: the measured share of
  // the dropped energy is below 1 and the search must rescale.
  BlockScene scene(kScales, 3);
  const auto hist = histogram_of(scene);
  const uint64_t values = scene.cache.valid_samples() * 3;
  for (double target : {30.0, 45.0, 60.0}) {
    SCOPED_TRACE(target);
    int iterations = 0;
    std::vector<std::string> trace;
    auto a = solve_psnr(scene.ctx, hist, PsnrTarget{target, 0.3, values}, CoefficientCoding{Quantization::Float32, 1.0},
                        iterations, [&](const std::string& line) { trace.push_back(line); });
    ASSERT_TRUE(a.ok()) << a.error().message();
    const double psnr = wavelet::psnr_db(a->valid_squared_error, 1.0, a->valid_values);
    EXPECT_GE(psnr, target);
    EXPECT_LE(psnr, target + 0.3);
    EXPECT_GE(iterations, 1);
    EXPECT_LE(iterations, 12);
    EXPECT_EQ(trace.size(), static_cast<size_t>(iterations));  // one trace line per pass
  }
}

TEST(PsnrSearch, NothingIsKeptWhenTheInputIsAlreadyBelowTheError) {
  BlockScene scene({0.0f, 0.0f});  // all-zero blocks: infinite PSNR with nothing kept
  const auto hist = histogram_of(scene);
  int iterations = 0;
  auto a = solve_psnr(scene.ctx, hist, PsnrTarget{40.0, 0.3, scene.cache.valid_samples() * 3},
                      CoefficientCoding{Quantization::Compact, 1.0}, iterations);
  ASSERT_TRUE(a.ok()) << a.error().message();
  EXPECT_EQ(a->stats.kept, 0u);
  EXPECT_EQ(iterations, 1);
}

// A stand-in for the parameter coder whose size falls as the step grows;
// the chosen step is returned in albedo_bytes (in 2^-20 units).
AlbedoBisection bisection(double target, std::vector<float>* tried) {
  AlbedoBisection p;
  p.target_bytes = target;
  p.ratio = 10;
  p.size_tolerance = 0.03;
  p.code_parameters = [tried](float step) -> Result<ContainerParts> {
    if (tried) tried->push_back(step);
    ContainerParts parts;
    parts.fixed_bytes_without_entries = static_cast<uint64_t>(200 + 1e6 / (1.0 + 4096.0 * step));
    parts.albedo_bytes = static_cast<uint64_t>(std::lround(step * 1048576.0));
    return parts;
  };
  return p;
}

TEST(AlbedoBisection, LandsWithinHalfTheTolerance) {
  int iterations = 0;
  auto parts = bisect_albedo_step(bisection(20000, nullptr), iterations);
  ASSERT_TRUE(parts.ok()) << parts.error().message();
  EXPECT_NEAR(static_cast<double>(parts->fixed_bytes_without_entries), 20000.0, 0.015 * 20000.0);
  EXPECT_LE(iterations, 16);
}

TEST(AlbedoBisection, TheCoarsestStepAboveTheBudgetIsAnImpossibleBudget) {
  std::vector<float> tried;
  int iterations = 0;
  auto parts = bisect_albedo_step(bisection(100, &tried), iterations);
  ASSERT_FALSE(parts.ok());
  EXPECT_EQ(parts.error().code(), ErrorCode::InvalidArgument);
  EXPECT_NE(parts.error().detail().find("impossible budget"), std::string::npos);
  ASSERT_EQ(tried.size(), 1u);  // the coarsest step (1) is tried first, and alone
  EXPECT_EQ(tried[0], 1.0f);
}

TEST(AlbedoBisection, ABudgetAboveTheFinestStepTakesTheFinestStep) {
  std::vector<float> tried;
  int iterations = 0;
  auto parts = bisect_albedo_step(bisection(1e9, &tried), iterations);
  ASSERT_TRUE(parts.ok()) << parts.error().message();
  ASSERT_EQ(tried.size(), 2u);
  EXPECT_EQ(tried[1], std::exp2(-14.0f));
  EXPECT_EQ(parts->albedo_bytes, static_cast<uint64_t>(std::lround(std::exp2(-14.0) * 1048576.0)));
}

}  // namespace
}  // namespace wtex::encoder
