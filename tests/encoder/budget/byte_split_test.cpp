// solve_byte_split on a small simulated sphere: the file lands on raw / R,
// the walk over albedo steps never ends below the step it started from, and
// a budget below the coded albedo is an impossible budget.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "common/container/container_reader.h"

#include "encoder/budget/byte_split.h"
#include "encoder/core/model_fit.h"
#include "tests/support/fitted_sphere.h"

namespace wtex::encoder {
namespace {

namespace fs = std::filesystem;

// A 96-pixel sphere on an 8-step turntable, sampled at m = 8, fitted once.
struct Sphere {
  std::unique_ptr<SampledSession> session;
  FittedModel model;
  PatchTransforms transform;
  EncodeOptions options;
};

const Sphere& sphere() {
  static Sphere s = [] {
    wtex_test::FittedSphere fitted = wtex_test::simulate_fitted_sphere(
        "wtex_byte_split_test", wtex_test::SphereSceneSize{.pixels = 96, .views = 8, .step_deg = 45}, 8);
    Sphere out{std::move(fitted.session), std::move(fitted.model), {}, fitted.options};
    out.transform = PatchTransforms::make(out.session->geometry.atlas, out.session->grid, out.options.transform).value();
    return out;
  }();
  return s;
}

// The byte split of one encode, with everything it points into.
struct Split {
  ParameterCoder coder;
  std::vector<glm::vec3> albedo;
  ResidualContext residual;
  PassContext passes;
  wavelet::MagnitudeHistogram histogram;
  ByteSplitProblem problem;

  Split(const Sphere& s, double ratio, std::vector<float> steps)
      : coder(*s.session, s.options, true, &s.transform.section()) {
    ContainerParts first = coder.code(s.model, 0.0f).value();
    albedo = first.decoded_albedo;
    residual.setup = &s.session->setup;
    residual.albedo = &albedo;
    residual.lobe = first.decoded_lobe;
    passes.residual = &residual;
    passes.samples = &s.session->samples();
    passes.transforms = &s.transform;
    passes.threads = 2;
    histogram = histogram_pass(passes).value();
    problem.passes = &passes;
    problem.residual_albedo = &albedo;
    problem.histogram = &histogram;
    problem.ratio = ratio;
    problem.size.target_bytes = static_cast<double>(s.session->samples().valid_samples() * 3) / ratio;
    problem.albedo_steps = std::move(steps);
    problem.first_step = first_albedo_step(problem.albedo_steps);
    problem.code_parameters = [this, &s](float step) { return coder.code(s.model, step); };
  }
};

TEST(ByteSplit, TheFileLandsOnTheBudgetAndTheWalkOnlyImproves) {
  const Sphere& s = sphere();
  Split walk(s, 4.0, albedo_step_candidates(0.0f));
  int iterations = 0;
  auto split = solve_byte_split(walk.problem, iterations);
  ASSERT_TRUE(split.ok()) << split.error().message();
  const double target = walk.problem.size.target_bytes;
  EXPECT_NEAR(static_cast<double>(split->file.container_bytes()), target, 0.03 * target);
  EXPECT_GT(iterations, 1);
  // The residual albedo is the winner's, as the decoder will see it.
  EXPECT_EQ(walk.albedo, split->fit.parts.decoded_albedo);

  // The start step alone: the walk ends at least as well.
  const std::vector<float> all = albedo_step_candidates(0.0f);
  Split start(s, 4.0, {all[first_albedo_step(all)]});
  int start_iterations = 0;
  auto alone = solve_byte_split(start.problem, start_iterations);
  ASSERT_TRUE(alone.ok()) << alone.error().message();
  // Compared where the walk compares them: at the target's bytes, along the
  // walk's slope (each search lands somewhere inside the tolerance).
  auto at_target = [&](const CompactFit& f) {
    const double fixed = static_cast<double>(f.parts.fixed_bytes_without_entries);
    return psnr_at_target(f.psnr_db, static_cast<double>(f.container_bytes) - fixed, target - fixed,
                          split->psnr_per_log_bytes);
  };
  EXPECT_GT(split->psnr_per_log_bytes, 0.0);
  EXPECT_GE(at_target(split->fit), at_target(alone->fit));
}

TEST(ByteSplit, PsnrAtTargetMovesAlongTheSlopeAndNeedsOne) {
  // 3 dB per factor e of bytes: 1% below the target gains about 0.03 dB.
  EXPECT_NEAR(psnr_at_target(30.0, 990.0, 1000.0, 3.0), 30.0 + 3.0 * std::log(1000.0 / 990.0), 1e-12);
  EXPECT_LT(psnr_at_target(30.0, 1010.0, 1000.0, 3.0), 30.0);
  // No slope, or nothing to scale: the PSNR as measured.
  EXPECT_EQ(psnr_at_target(30.0, 990.0, 1000.0, 0.0), 30.0);
  EXPECT_EQ(psnr_at_target(30.0, 0.0, 1000.0, 3.0), 30.0);
  EXPECT_EQ(psnr_at_target(30.0, 990.0, 0.0, 3.0), 30.0);
}

TEST(ByteSplit, ABudgetBelowTheCodedAlbedoIsAnImpossibleBudget) {
  Split split(sphere(), 5000.0, albedo_step_candidates(0.0f));
  int iterations = 0;
  auto r = solve_byte_split(split.problem, iterations);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::InvalidArgument);
  EXPECT_NE(r.error().detail().find("impossible budget"), std::string::npos) << r.error().detail();
  EXPECT_NE(r.error().detail().find("the coded albedo alone takes"), std::string::npos) << r.error().detail();
}

// The size search against a rival fit (SizeRival): one estimated clearly
// better ends the search after its first build outside the tolerance; one
// clearly worse changes nothing, and the search measures its own slope.
TEST(SizeFit, ARivalEstimatedBetterEndsTheSearchAfterOneBuild) {
  const Sphere& s = sphere();
  Split split(s, 4.0, {16.0f / 255.0f});
  const SizeSearch& search = split.problem.size;
  // 20 bytes per coefficient: the first request is far too small to land.
  double seed = 20.0;
  const SizeRival better{200.0, search.target_bytes, 5.0};
  int iterations = 0;
  auto stopped = fit_to_size(split.passes, split.histogram, split.problem.code_parameters(16.0f / 255.0f).value(),
                             search, iterations, &seed, nullptr, &better);
  ASSERT_TRUE(stopped.ok()) << stopped.error().message();
  EXPECT_TRUE(stopped->outranked);
  EXPECT_FALSE(stopped->applied.has_value());
  EXPECT_EQ(iterations, 1);
  EXPECT_LT(stopped->psnr_db, better.psnr_db - kRivalMarginDb);

  seed = 20.0;
  const SizeRival worse{-100.0, search.target_bytes, 5.0};
  iterations = 0;
  auto landed = fit_to_size(split.passes, split.histogram, split.problem.code_parameters(16.0f / 255.0f).value(),
                            search, iterations, &seed, nullptr, &worse);
  ASSERT_TRUE(landed.ok()) << landed.error().message();
  EXPECT_FALSE(landed->outranked);
  ASSERT_TRUE(landed->applied.has_value());
  EXPECT_GT(iterations, 1);
  EXPECT_NEAR(static_cast<double>(landed->container_bytes), search.target_bytes,
              search.size_tolerance * search.target_bytes);
  EXPECT_GT(landed->psnr_per_log_bytes, 0.0);  // PSNR grew with the bytes between its builds
}

// A context-coded section has the same bytes at every zstd level: the
// winning search build is kept as the file and read back whole, with no
// further build. A compact-zstd one is built again at the file's level.
TEST(SizeFit, AContextCodedWinnerKeepsItsSearchBuildAsTheFile) {
  const Sphere& s = sphere();
  Split split(s, 4.0, {16.0f / 255.0f});
  ContainerParts parts = split.problem.code_parameters(16.0f / 255.0f).value();
  ASSERT_EQ(parts.entry_encoding, container::EntryEncoding::ContextCoded);
  int iterations = 0;
  SizeSearchCalibration calibration;
  auto fit = fit_to_size(split.passes, split.histogram, std::move(parts), split.problem.size, iterations, nullptr,
                         &calibration);
  ASSERT_TRUE(fit.ok()) << fit.error().message();
  ASSERT_TRUE(fit->built.has_value());
  const std::vector<uint8_t> searched = fit->built->file;
  const int searched_iterations = iterations;
  // What the finish does, from its trace: a kept build, no file-level build.
  std::vector<std::string> lines;
  SizeSearch traced = split.problem.size;
  traced.trace = [&lines](const std::string& line) { lines.push_back(line); };
  BuiltContainer file;
  auto done = finish_at_file_level(split.passes, split.histogram, std::move(fit.value()), traced, iterations,
                                   calibration, file);
  ASSERT_TRUE(done.ok()) << done.error().message();
  EXPECT_EQ(file.file, searched);
  EXPECT_EQ(iterations, searched_iterations);
  EXPECT_FALSE(done->built.has_value());
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("search build kept as the file"), std::string::npos) << lines[0];
  EXPECT_TRUE(container::parse_container(file.file, "kept").ok());

  ContainerParts zstd_parts = split.problem.code_parameters(16.0f / 255.0f).value();
  zstd_parts.entry_encoding = container::EntryEncoding::Compact;
  SizeSearchCalibration zstd_calibration;
  auto zstd_fit = fit_to_size(split.passes, split.histogram, std::move(zstd_parts), split.problem.size, iterations,
                              nullptr, &zstd_calibration);
  ASSERT_TRUE(zstd_fit.ok()) << zstd_fit.error().message();
  EXPECT_FALSE(zstd_fit->built.has_value());
}

}  // namespace
}  // namespace wtex::encoder
