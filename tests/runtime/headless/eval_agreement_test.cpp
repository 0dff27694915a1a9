// Render agreement with the encoder's evaluation: a headless GPU render at
// --view-index N of the fish scene must match wtex-eval's CPU image-space
// re-rendering of the same captured view (encoder/core/image_space_score.*,
// written with `wtex-eval --images DIR`) at >= 50 dB PSNR over the pixels
// both cover. The container is small (--coefficients 60000) so the test
// stays short; it is encoded with the default (separable) decomposition.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <gtest/gtest.h>

#include "common/image/image_io.h"
#include "runtime_test_util.h"

namespace {
using namespace wtex::runtime;
namespace fs = std::filesystem;

struct Fish {
  fs::path container, session, renders;
};

// Made once per process: simulate fish, encode, wtex-eval --images.
const Fish& fish() {
  static const Fish f = [] {
    Fish out;
    const fs::path dir = runtime_test::scratch() / "fish";
    fs::create_directories(dir);
    out.session = dir / "session";
    out.container = dir / "fish.wtex";
    out.renders = dir / "eval_images";
    std::string log;
    const fs::path scene = fs::path(WTEX_SOURCE_DIR) / "assets" / "scenes" / "fish.json";
    if (runtime_test::run(runtime_test::bin("wtex-simulate").string() + " " + scene.string() + " -o " +
                              out.session.string() + " --quiet",
                          &log) != 0)
      throw std::runtime_error("wtex-simulate failed: " + log);
    if (runtime_test::run(runtime_test::bin("wtex-encode").string() + " " + out.session.string() + " -o " +
                              out.container.string() + " --coefficients 60000 --quiet",
                          &log) != 0)
      throw std::runtime_error("wtex-encode failed: " + log);
    if (runtime_test::run(runtime_test::bin("wtex-eval").string() + " " + out.container.string() + " " +
                              out.session.string() + " --images " + out.renders.string(),
                          &log) != 0)
      throw std::runtime_error("wtex-eval failed: " + log);
    return out;
  }();
  return f;
}

TEST(EvalAgreement, ViewIndexMatchesWtexEvalImageSpaceRender) {
  auto ctx = runtime_test::test_context();
  const Fish& f = fish();
  ViewerOptions o = runtime_test::test_options();
  ViewerBenchOptions b;
  auto v = Viewer::open(*ctx, f.container, o, b);
  ASSERT_TRUE(v.ok()) << v.error().message();
  ASSERT_TRUE(v.value()->container().coefficients.has_value());
  EXPECT_EQ(v.value()->container().coefficients->decomposition(), wtex::container::BlockDecomposition::Separable);
  for (uint32_t view : {3u, 20u}) {
    auto s = setup_view(v.value()->container(), ViewRequest{view, {}, {}, {}, 0, 0});
    ASSERT_TRUE(s.ok()) << s.error().message();
    ASSERT_EQ(s->weights.size(), 1u);
    const uint32_t grid = s->weights[0].flat_index;
    ASSERT_TRUE(v.value()->render(s.value()).ok());
    auto gpu = v.value()->read_frame(true);
    ASSERT_TRUE(gpu.ok());
    char name[32];
    std::snprintf(name, sizeof name, "grid_%04u.exr", grid);
    auto cpu = wtex::read_image(f.renders / name, wtex::TransferFunction::Linear);
    ASSERT_TRUE(cpu.ok()) << cpu.error().message();
    ASSERT_EQ(cpu->width, gpu->width);
    ASSERT_EQ(cpu->height, gpu->height);
    // wtex-eval writes 0 where it rendered nothing (uncovered, saturated
    // input or a degenerate face): a pixel it covered is not all zero.
    double se = 0;
    size_t both = 0, gpu_only = 0, eval_only = 0;
    for (int y = 0; y < gpu->height; ++y)
      for (int x = 0; x < gpu->width; ++x) {
        const bool g = gpu->at(x, y, 3) > 0.5f;
        const bool e = cpu->at(x, y, 0) != 0.0f || cpu->at(x, y, 1) != 0.0f || cpu->at(x, y, 2) != 0.0f;
        gpu_only += g && !e;
        eval_only += e && !g;
        if (!(g && e)) continue;
        ++both;
        for (int k = 0; k < 3; ++k) se += std::pow(double(gpu->at(x, y, k)) - cpu->at(x, y, k), 2);
      }
    ASSERT_GT(both, 10000u) << "view " << view;
    EXPECT_LT(eval_only, both / 50) << "wtex-eval covers pixels the GPU does not";
    const double mse = se / (3.0 * double(both));  // both > 0 asserted above
    const double psnr = mse > 0 ? 10 * std::log10(1.0 / mse) : 200.0;
    std::printf("[ eval   ] view %u (grid %u): %.1f dB over %zu pixels (GPU only %zu, eval only %zu)\n", view, grid,
                psnr, both, gpu_only, eval_only);
    EXPECT_GE(psnr, 50.0) << "view " << view;
  }
  EXPECT_EQ(v.value()->context().validation_faults(), 0u);
}

}  // namespace
