// Relighting a light × view container (--at, --light-...): a small sphere on
// a turntable under 3 lamps fixed in the lab that fire one at a time (the
// turntable-lights rig; axes turntable_deg × light_index). At a grid point
// whose lamp is not the first the headless render must match wtex-eval's
// CPU image-space render of that grid point (>= 50 dB), differ from the
// frame of the first lamp, and match the captured image of its lamp as well
// as the container does overall (image-space PSNR - 1 dB). Between lamps
// the GPU frame matches the CPU reference renderer, with both the lights
// and the residual blended.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/image/image_io.h"
#include "runtime/cpu_reference_renderer.h"
#include "runtime_test_util.h"

namespace {
using namespace wtex::runtime;
namespace fs = std::filesystem;

struct Relit {
  fs::path session, container, renders;
  double container_image_psnr = 0;
};

// Made once per process: the lamp container and wtex-eval --images --json of it.
const Relit& relit() {
  static const Relit r = [] {
    Relit out;
    const runtime_test::LampContainer& c = runtime_test::turntable_lights_container();
    out.session = c.session;
    out.container = c.container;
    out.renders = c.container.parent_path() / "eval_images";
    const fs::path json = c.container.parent_path() / "eval.json";
    std::string log;
    if (runtime_test::run(runtime_test::bin("wtex-eval").string() + " " + out.container.string() + " " +
                              out.session.string() + " --images " + out.renders.string() + " --json " + json.string(),
                          &log) != 0)
      throw std::runtime_error("wtex-eval failed: " + log);
    std::ifstream in(json);
    out.container_image_psnr = nlohmann::json::parse(in)["psnr_image_db"].get<double>();
    return out;
  }();
  return r;
}

// The captured image of grid point (view, lamp): I(0°) + I(90°) = I_d + I_s,
// what wtex-eval's image-space score compares with.
wtex::ImageF captured_image(const fs::path& session, uint32_t view, uint32_t lamp) {
  std::ifstream in(session / "session.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  wtex::ImageF sum;
  int found = 0;
  for (const auto& im : s["images"]) {
    if (im["indices"][0].get<uint32_t>() != view || im["indices"][1].get<uint32_t>() != lamp) continue;
    auto img = wtex::read_image(session / im["file"].get<std::string>(), wtex::TransferFunction::Linear);
    if (!img.ok()) throw std::runtime_error(img.error().message());
    const double exposure = im["exposure"].get<double>();  // > 0 (session validation)
    if (found++ == 0) sum = wtex::ImageF(img->width, img->height, 3);
    for (int y = 0; y < img->height; ++y)
      for (int x = 0; x < img->width; ++x)
        for (int k = 0; k < 3; ++k) sum.at(x, y, k) += float(img->at(x, y, k) / exposure);
  }
  if (found != 2) throw std::runtime_error("expected 2 polarizer images of grid point");
  return sum;
}

// PSNR (peak 1) of the GPU frame's RGB against `ref` over the pixels both
// cover (the references write 0 where they rendered or saw nothing).
double psnr_over_gpu_pixels(const wtex::ImageF& gpu, const wtex::ImageF& ref) {
  double se = 0;
  size_t n = 0;
  for (int y = 0; y < gpu.height; ++y)
    for (int x = 0; x < gpu.width; ++x) {
      if (gpu.at(x, y, 3) < 0.5f) continue;
      if (ref.at(x, y, 0) == 0.0f && ref.at(x, y, 1) == 0.0f && ref.at(x, y, 2) == 0.0f) continue;
      ++n;
      for (int k = 0; k < 3; ++k) se += std::pow(double(gpu.at(x, y, k)) - ref.at(x, y, k), 2);
    }
  EXPECT_GT(n, 1000u);
  const double mse = se / (3.0 * double(std::max<size_t>(n, 1)));  // n >= 1 guarded
  return mse > 0 ? 10 * std::log10(1.0 / mse) : 200.0;
}

wtex::ImageF render(Viewer& v, const ViewRequest& req) {
  auto s = setup_view(v.container(), req);
  if (!s.ok()) throw std::runtime_error(s.error().message());
  auto t = v.render(s.value());
  if (!t.ok()) throw std::runtime_error(t.error().message());
  auto f = v.read_frame(true);
  if (!f.ok()) throw std::runtime_error(f.error().message());
  return f.value();
}

TEST(Relight, LampNotFirstMatchesEvalAndItsCapturedImage) {
  const Relit& r = relit();
  auto ctx = runtime_test::test_context();
  auto v = Viewer::open(*ctx, r.container, runtime_test::test_options());
  ASSERT_TRUE(v.ok()) << v.error().message();
  const auto& axes = v.value()->container().metadata.sampling_axes;
  ASSERT_EQ(axes.size(), 2u);
  ASSERT_EQ(axes[1].name, "light_index");
  ASSERT_EQ(axes[1].role, wtex::container::AxisRole::Light);
  const uint32_t view = 3, lamp = 2, grid = view * 3 + lamp;
  ViewRequest first{view, {}, {}, {}, 0, 0};
  ViewRequest relit_req = first;
  relit_req.at = {{"light_index", double(lamp)}};
  const wtex::ImageF lamp0 = render(*v.value(), first);
  const wtex::ImageF lit = render(*v.value(), relit_req);
  char name[32];
  std::snprintf(name, sizeof name, "grid_%04u.exr", grid);
  auto eval = wtex::read_image(r.renders / name, wtex::TransferFunction::Linear);
  ASSERT_TRUE(eval.ok()) << eval.error().message();
  const double vs_eval = psnr_over_gpu_pixels(lit, eval.value());
  const double vs_first = psnr_over_gpu_pixels(lit, lamp0);
  const double vs_captured = psnr_over_gpu_pixels(lit, captured_image(r.session, view, lamp));
  const double first_vs_captured = psnr_over_gpu_pixels(lamp0, captured_image(r.session, view, lamp));
  std::printf("[ relight] view %u lamp %u: %.1f dB vs wtex-eval, %.1f dB vs the lamp-0 frame, %.1f dB vs its "
              "captured image (lamp-0 frame: %.1f dB; container image-space %.1f dB)\n",
              view, lamp, vs_eval, vs_first, vs_captured, first_vs_captured, r.container_image_psnr);
  EXPECT_GE(vs_eval, 50.0);
  EXPECT_LT(vs_first, 30.0) << "relighting changed little";
  EXPECT_GE(vs_captured, r.container_image_psnr - 1.0);
  EXPECT_LT(first_vs_captured, vs_captured - 5.0) << "the first lamp's frame matches the relit image as well";
  EXPECT_EQ(ctx->validation_faults(), 0u);
}

TEST(Relight, BetweenLampsMatchesCpuReference) {
  const Relit& r = relit();
  auto ctx = runtime_test::test_context();
  auto v = Viewer::open(*ctx, r.container, runtime_test::test_options());
  ASSERT_TRUE(v.ok()) << v.error().message();
  ViewRequest req{std::nullopt, 100.0, 10.0, {}, 80, 80};
  req.at = {{"light_index", 1.4}};
  auto s = setup_view(v.value()->container(), req);
  ASSERT_TRUE(s.ok()) << s.error().message();
  ASSERT_EQ(s->lights.size(), 2u) << "lamps 1 and 2 blended";
  EXPECT_EQ(s->weights.size(), 4u) << "two turntable steps × two lamps";
  const wtex::ImageF gpu = render(*v.value(), req);
  auto cpu = render_cpu_reference(v.value()->container(), s.value(), RenderMode::Full, 1.0);
  ASSERT_TRUE(cpu.ok()) << cpu.error().message();
  const double psnr = psnr_over_gpu_pixels(gpu, cpu->color);
  std::printf("[ relight] orbit 100 deg, light_index 1.4: %.1f dB vs the CPU reference\n", psnr);
  EXPECT_GE(psnr, 50.0);
  EXPECT_EQ(ctx->validation_faults(), 0u);
}

}  // namespace
