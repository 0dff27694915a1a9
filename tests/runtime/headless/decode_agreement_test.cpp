// GPU residual atlas vs the CPU reference decode (BlockDecoder, blended over
// the interpolation weights) within 1e-4 absolute, at sampled and
// interpolated views and several budgets, with validation on.
#include <cmath>

#include <gtest/gtest.h>

#include "runtime/cpu_reference_renderer.h"
#include "runtime_test_util.h"

namespace {
using namespace wtex::runtime;

void expect_atlas_agrees(Viewer& v, const std::vector<wtex::decode::GridWeight>& weights, double budget) {
  ViewSetup s;
  auto base = setup_view(v.container(), ViewRequest{0u, {}, {}, {}, 32, 32});
  ASSERT_TRUE(base.ok()) << base.error().message();
  s = base.value();
  s.weights = weights;
  ASSERT_TRUE(v.set_budget(budget).ok());
  auto t = v.render(s);
  ASSERT_TRUE(t.ok()) << t.error().message();
  ASSERT_TRUE(t->decoded);
  auto gpu = v.read_residual_atlas();
  ASSERT_TRUE(gpu.ok()) << gpu.error().message();
  auto cpu = decode_residual_atlas_cpu(v.container(), weights, budget);
  ASSERT_TRUE(cpu.ok()) << cpu.error().message();
  ASSERT_EQ(gpu->size(), cpu->size());
  double max_err = 0, max_abs = 0;
  size_t worst = 0;
  for (size_t i = 0; i < cpu->size(); ++i) {
    if (std::abs(gpu.value()[i] - cpu.value()[i]) > max_err) worst = i;
    max_err = std::max(max_err, double(std::abs(gpu.value()[i] - cpu.value()[i])));
    max_abs = std::max(max_abs, double(std::abs(cpu.value()[i])));
  }
  const uint32_t W = v.container().atlas.width, H = v.container().atlas.height;
  EXPECT_LE(max_err, 1e-4) << "budget " << budget << ", worst at layer " << worst / (size_t(W) * H) << " texel ("
                           << worst % W << ", " << (worst / W) % H << "): GPU " << gpu.value()[worst] << " CPU "
                           << cpu.value()[worst];
  EXPECT_GT(max_abs, 1e-3) << "the residual is not trivially zero";
}

class DecodeAgreement : public ::testing::Test {
 protected:
  void SetUp() override {
    auto v = Viewer::open(runtime_test::sphere_container(), runtime_test::test_options());
    ASSERT_TRUE(v.ok()) << v.error().message();
    viewer = std::move(v.value());
  }
  void TearDown() override {
    if (viewer) {
      EXPECT_EQ(viewer->context().validation_faults(), 0u);
    }
  }
  std::unique_ptr<Viewer> viewer;
};

TEST_F(DecodeAgreement, SampledViewsAllBudgets) {
  for (double budget : {1.0, 0.5, 0.1})
    for (uint32_t g : {0u, 13u, 35u}) expect_atlas_agrees(*viewer, {{g, 1.0f}}, budget);
}

TEST_F(DecodeAgreement, InterpolatedViews) {
  const auto& axes = viewer->container().metadata.sampling_axes;
  for (double pos : {37.0, 355.0, 123.4}) {
    auto w = wtex::decode::interpolation_weights(axes, {pos});
    ASSERT_TRUE(w.ok());
    ASSERT_EQ(w->size(), 2u);
    for (double budget : {1.0, 0.3}) expect_atlas_agrees(*viewer, w.value(), budget);
  }
}

TEST_F(DecodeAgreement, SmallerBudgetIsACoarserDecode) {
  ViewSetup s = setup_view(viewer->container(), ViewRequest{3u, {}, {}, {}, 32, 32}).value();
  auto full = decode_residual_atlas_cpu(viewer->container(), s.weights, 1.0).value();
  auto error_at = [&](double budget) {
    EXPECT_TRUE(viewer->set_budget(budget).ok());
    EXPECT_TRUE(viewer->render(s).ok());
    auto gpu = viewer->read_residual_atlas().value();
    double err = 0;
    for (size_t i = 0; i < full.size(); ++i) err += (gpu[i] - full[i]) * double(gpu[i] - full[i]);
    return err;
  };
  EXPECT_LT(error_at(1.0), 1e-6);
  EXPECT_GT(error_at(0.05), 1e-4);
}

}  // namespace
