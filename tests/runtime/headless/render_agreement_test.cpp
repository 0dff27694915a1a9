// Headless GPU render at --view-index N vs the CPU image-space reference of
// the same view: >= 50 dB PSNR over the pixels both cover (peak 1).
#include <cmath>

#include <gtest/gtest.h>

#include "common/image/image_io.h"
#include "runtime/cpu_reference_renderer.h"
#include "runtime/frame_upscale.h"
#include "runtime_test_util.h"

namespace {
using namespace wtex::runtime;

struct Comparison {
  double psnr = 0;
  size_t both = 0, either = 0;
};

Comparison compare(const wtex::ImageF& gpu, const CpuRender& cpu) {
  Comparison c;
  double se = 0;
  for (int y = 0; y < gpu.height; ++y)
    for (int x = 0; x < gpu.width; ++x) {
      // Alpha is 1 where the GPU drew a face (cleared to 0 elsewhere).
      const bool cpu_cov = cpu.coverage.at(x, y, 0) > 0;
      const bool gpu_cov = gpu.at(x, y, 3) > 0.5f;
      if (cpu_cov || gpu_cov) ++c.either;
      if (!(cpu_cov && gpu_cov)) continue;
      ++c.both;
      for (int k = 0; k < 3; ++k) {
        const double d = gpu.at(x, y, k) - cpu.color.at(x, y, k);
        se += d * d;
      }
    }
  const double mse = c.both ? se / (3.0 * c.both) : 0;  // guarded: no covered pixel gives mse 0
  c.psnr = mse > 0 ? 10 * std::log10(1.0 / mse) : 200.0;
  return c;
}

void save_failure(const std::string& name, const wtex::ImageF& gpu, const CpuRender& cpu) {
  const auto dir = std::filesystem::path(WTEX_BINARY_DIR) / "test_output";
  std::filesystem::create_directories(dir);
  wtex::ImageF rgb(gpu.width, gpu.height, 3), diff(gpu.width, gpu.height, 3);
  for (size_t i = 0; i < rgb.pixel_count(); ++i)
    for (int k = 0; k < 3; ++k) {
      rgb.data[3 * i + k] = gpu.data[4 * i + k];
      diff.data[3 * i + k] = std::abs(gpu.data[4 * i + k] - cpu.color.data[3 * i + k]) * 10;
    }
  (void)wtex::write_image(rgb, dir / (name + "_gpu.exr"), 32, wtex::TransferFunction::Linear);
  (void)wtex::write_image(cpu.color, dir / (name + "_cpu.exr"), 32, wtex::TransferFunction::Linear);
  (void)wtex::write_image(diff, dir / (name + "_diff10.exr"), 32, wtex::TransferFunction::Linear);
}

void expect_render_agrees(const std::string& name, Viewer& v, const ViewRequest& req, RenderMode mode) {
  auto s = setup_view(v.container(), req);
  ASSERT_TRUE(s.ok()) << s.error().message();
  auto t = v.render(s.value());
  ASSERT_TRUE(t.ok()) << t.error().message();
  auto gpu = v.read_frame(true);
  ASSERT_TRUE(gpu.ok());
  auto cpu = render_cpu_reference(v.container(), s.value(), mode, 1.0);
  ASSERT_TRUE(cpu.ok()) << cpu.error().message();
  const Comparison c = compare(gpu.value(), cpu.value());
  EXPECT_GT(c.both, 0.3 * c.either) << name;
  EXPECT_GE(double(c.both), 0.97 * double(c.either)) << name << ": coverage differs beyond silhouette pixels";
  EXPECT_GE(c.psnr, 50.0) << name;
  if (c.psnr < 50.0) save_failure(name, gpu.value(), cpu.value());
  std::printf("[ render ] %s: %.1f dB over %zu covered pixels\n", name.c_str(), c.psnr, c.both);
}

// A frame the governor renders at half resolution (runtime/frame_governor.h)
// is the frame of the half-size view, stretched: it matches the CPU
// reference of the 80x80 view upscaled by the same bilinear stretch.
TEST(RenderAgreement, HalfScaleFrameIsTheHalfSizeViewUpscaled) {
  auto ctx = runtime_test::test_context();
  auto v = Viewer::open(*ctx, runtime_test::sphere_container(), runtime_test::test_options());
  ASSERT_TRUE(v.ok()) << v.error().message();
  const ViewRequest full{std::nullopt, 47.0, 10.0, 4.5, 160, 160};
  ViewRequest half = full;
  half.width = half.height = 80;
  auto s = setup_view(v.value()->container(), full);
  auto sh = setup_view(v.value()->container(), half);
  ASSERT_TRUE(s.ok() && sh.ok());
  auto t = v.value()->render(s.value(), 0.5);
  ASSERT_TRUE(t.ok()) << t.error().message();
  EXPECT_EQ(v.value()->rendered_width(), 80u);
  auto gpu = v.value()->read_frame(true);
  ASSERT_TRUE(gpu.ok());
  ASSERT_EQ(gpu->width, 160);
  auto cpu = render_cpu_reference(v.value()->container(), sh.value(), RenderMode::Full, 1.0);
  ASSERT_TRUE(cpu.ok()) << cpu.error().message();
  CpuRender up;
  up.color = upscale_bilinear(cpu->color, 80, 80, 160, 160);
  up.coverage = upscale_bilinear(cpu->coverage, 80, 80, 160, 160);
  const Comparison c = compare(gpu.value(), up);
  std::printf("[ render ] half scale: %.1f dB over %zu covered pixels\n", c.psnr, c.both);
  EXPECT_GT(c.both, 3000u);
  EXPECT_GE(c.psnr, 50.0);
  EXPECT_EQ(ctx->validation_faults(), 0u);
}

TEST(RenderAgreement, ViewIndexMatchesCpuReferenceFull) {
  auto ctx = runtime_test::test_context();
  for (uint32_t view : {0u, 5u, 21u}) {
    ViewerOptions o = runtime_test::test_options();
    ViewerBenchOptions b;
    auto v = Viewer::open(*ctx, runtime_test::sphere_container(), o, b);
    ASSERT_TRUE(v.ok()) << v.error().message();
    expect_render_agrees("view" + std::to_string(view), *v.value(), ViewRequest{view, {}, {}, {}, 0, 0},
                         RenderMode::Full);
    EXPECT_EQ(v.value()->context().validation_faults(), 0u);
  }
}

TEST(RenderAgreement, ModesAndOrbitMatchCpuReference) {
  auto ctx = runtime_test::test_context();
  for (RenderMode mode : {RenderMode::Model, RenderMode::Diffuse, RenderMode::Specular, RenderMode::Residual}) {
    ViewerOptions o = runtime_test::test_options();
    ViewerBenchOptions b;
    o.mode = mode;
    auto v = Viewer::open(*ctx, runtime_test::sphere_container(), o, b);
    ASSERT_TRUE(v.ok()) << v.error().message();
    expect_render_agrees("mode" + std::to_string(int(mode)), *v.value(), ViewRequest{7u, {}, {}, {}, 0, 0}, mode);
    // An interpolated orbit view at another size.
    expect_render_agrees("orbit" + std::to_string(int(mode)), *v.value(),
                         ViewRequest{std::nullopt, 47.0, 10.0, 4.5, 120, 90}, mode);
    EXPECT_EQ(v.value()->context().validation_faults(), 0u);
  }
}

// The fragment shader loops over a light count fixed per pipeline
// (shade.frag LIGHT_COUNT): a frame with another count builds its own
// pipeline and must still agree with the CPU reference. The sphere has one
// rig light; switching it on three times is three equal lights.
TEST(RenderAgreement, EachLightCountGetsItsOwnPipelineAndAgrees) {
  auto ctx = runtime_test::test_context();
  ViewerOptions o = runtime_test::test_options();
  ViewerBenchOptions b;
  auto v = Viewer::open(*ctx, runtime_test::sphere_container(), o, b);
  ASSERT_TRUE(v.ok()) << v.error().message();
  double mean[2] = {0, 0};
  const std::vector<uint32_t> counts[] = {{0u}, {0u, 0u, 0u}, {0u}};
  for (int i = 0; i < 3; ++i) {
    ViewRequest req{4u, {}, {}, {}, 0, 0};
    req.lights = counts[i];
    expect_render_agrees("lights" + std::to_string(counts[i].size()) + "_" + std::to_string(i), *v.value(), req,
                         RenderMode::Full);
    auto img = v.value()->read_frame(false);
    ASSERT_TRUE(img.ok());
    double sum = 0;
    for (float x : img->data) sum += x;
    if (i < 2) mean[i] = sum / double(img->data.size());
  }
  // Three lights are brighter than one: the loop ran over all three.
  EXPECT_GT(mean[1], 2.5 * mean[0]);
  EXPECT_EQ(v.value()->context().validation_faults(), 0u);
}

// The default RGBA16F target holds the shader's float32 result rounded to
// half: within one ulp of half precision, 2^-10 relative, of the RGBA32F target
// (--frame-format float) at every pixel (Vulkan lets the attachment write
// round toward zero, and llvmpipe does), and both agree with the CPU
// reference.
TEST(RenderAgreement, HalfTargetIsTheFloatTargetRoundedToHalf) {
  auto ctx = runtime_test::test_context();
  wtex::ImageF frames[2];
  const FrameFormat formats[2] = {FrameFormat::Half, FrameFormat::Float};
  for (int k = 0; k < 2; ++k) {
    ViewerOptions o = runtime_test::test_options();
    ViewerBenchOptions b;
    o.frame_format = formats[k];
    auto v = Viewer::open(*ctx, runtime_test::sphere_container(), o, b);
    ASSERT_TRUE(v.ok()) << v.error().message();
    expect_render_agrees(std::string("target_") + frame_format_name(formats[k]), *v.value(),
                         ViewRequest{std::nullopt, 33.0, 15.0, 4.0, 96, 80}, RenderMode::Full);
    auto img = v.value()->read_frame(true);
    ASSERT_TRUE(img.ok()) << img.error().message();
    frames[k] = std::move(img.value());
    EXPECT_EQ(v.value()->context().validation_faults(), 0u);
  }
  size_t differ = 0;
  for (size_t i = 0; i < frames[0].data.size(); ++i) {
    const float h = frames[0].data[i], f = frames[1].data[i];
    // One ulp of half precision: relative 2^-10, or 2^-24 absolute below its normal range.
    ASSERT_LE(std::fabs(h - f), std::fabs(f) * 0x1p-10f + 0x1p-24f) << "value " << i;
    if (h != f) ++differ;
  }
  EXPECT_GT(differ, frames[0].data.size() / 10) << "the float target should keep bits the half target drops";
}

// Clearing and rendering only the mesh's screen rectangle (with the last
// frame's) must leave exactly the image of clearing the whole target, while
// the sphere jumps across the frame, comes close enough that the camera is
// inside its bounding box, and moves away again.
TEST(RenderAgreement, ObjectRectClearEqualsWholeTargetClear) {
  auto ctx = runtime_test::test_context();
  std::unique_ptr<Viewer> viewers[2];
  for (int k = 0; k < 2; ++k) {
    ViewerOptions o = runtime_test::test_options();
    ViewerBenchOptions b;
    b.clear_object_rect = k == 0;
    auto v = Viewer::open(*ctx, runtime_test::sphere_container(), o, b);
    ASSERT_TRUE(v.ok()) << v.error().message();
    viewers[k] = std::move(v.value());
  }
  struct Step {
    double azimuth, distance, pan_x;
    bool partial;  // the rectangle (this frame's with the last one's) is less than the frame
  };
  const Step steps[] = {{10, 4.0, 0.0, false},   // first frame: the whole target
                        {20, 6.0, -1.5, false},  // the whole target again: the last frame's rectangle
                        {35, 6.0, 1.5, true},    {50, 6.0, 1.5, true},
                        {65, 0.9, 0.0, false},   // the camera inside the box: the whole frame
                        {80, 8.0, -2.0, false},  {95, 8.0, -2.0, true}};
  const uint32_t frame_pixels = 128 * 96;
  for (const Step& st : steps) {
    ViewRequest req{std::nullopt, st.azimuth, 5.0, st.distance, 128, 96};
    req.target_offset = {st.pan_x, 0.0, 0.0};
    wtex::ImageF img[2];
    runtime_test::render_each(viewers, req, img);
    ASSERT_FALSE(HasFatalFailure());
    ASSERT_EQ(img[0].data, img[1].data) << "azimuth " << st.azimuth;
    EXPECT_EQ(viewers[1]->last_render_area().area(), frame_pixels);
    if (st.partial) {
      EXPECT_LT(viewers[0]->last_render_area().area(), frame_pixels) << "azimuth " << st.azimuth;
    }
  }
  for (auto& v : viewers) EXPECT_EQ(v->context().validation_faults(), 0u);
}

// Orbiting between the same two captured views: the first frame decodes
// the blend, the second the two samples apart, and the draw then blends
// them per fragment and agrees with the CPU reference; the third frame
// decodes only the few blocks that turned to face the camera.
TEST(RenderAgreement, OrbitBetweenTwoSamplesBlendsTheirSlots) {
  auto ctx = runtime_test::test_context();
  ViewerOptions o = runtime_test::test_options();
  ViewerBenchOptions b;
  // Float targets: the two viewers' frames are compared far below a
  // half-float step.
  o.frame_format = FrameFormat::Float;
  auto v = Viewer::open(*ctx, runtime_test::sphere_container(), o, b);
  ASSERT_TRUE(v.ok()) << v.error().message();
  Viewer& viewer = *v.value();
  // The same views with each view's blend decoded into one slot: the same
  // rasterization, so the frames may differ only by the rounding of the
  // two sums (the CPU reference is 50 dB away, which a small residual drawn
  // wrong could stay within).
  b.sample_slots = false;
  auto bv = Viewer::open(*ctx, runtime_test::sphere_container(), o, b);
  ASSERT_TRUE(bv.ok()) << bv.error().message();
  Viewer& blended = *bv.value();
  const uint32_t blocks = viewer.container().coefficients->block_count();
  uint64_t decoded[3] = {};
  const double azimuth[3] = {32.0, 37.0, 35.0};
  for (int i = 0; i < 3; ++i) {
    auto s = setup_view(viewer.container(), ViewRequest{std::nullopt, azimuth[i], 10.0, 4.5, 120, 90});
    ASSERT_TRUE(s.ok()) << s.error().message();
    ASSERT_EQ(s->weights.size(), 2u);
    auto t = viewer.render(s.value());
    ASSERT_TRUE(t.ok()) << t.error().message();
    decoded[i] = t->decoded_blocks;
    auto gpu = viewer.read_frame(true);
    ASSERT_TRUE(gpu.ok());
    auto cpu = render_cpu_reference(viewer.container(), s.value(), RenderMode::Full, 1.0);
    ASSERT_TRUE(cpu.ok()) << cpu.error().message();
    const Comparison c = compare(gpu.value(), cpu.value());
    EXPECT_GE(c.psnr, 50.0) << "azimuth " << azimuth[i];
    EXPECT_GE(double(c.both), 0.97 * double(c.either));
    ASSERT_TRUE(blended.render(s.value()).ok());
    auto one_slot = blended.read_frame(true);
    ASSERT_TRUE(one_slot.ok());
    float max_diff = 0;
    for (size_t k = 0; k < gpu->data.size(); ++k)
      max_diff = std::max(max_diff, std::abs(gpu->data[k] - one_slot->data[k]));
    EXPECT_LE(max_diff, 1e-5f) << "azimuth " << azimuth[i] << ": two slots against the blend in one";
  }
  EXPECT_GT(decoded[0], uint64_t(blocks) / 4) << "the blend, the blocks facing the camera";
  EXPECT_GT(decoded[1], uint64_t(blocks) / 2) << "both samples apart";
  EXPECT_LT(decoded[2], uint64_t(blocks) / 10) << "the same two samples: only newly visible blocks";
  EXPECT_EQ(viewer.context().validation_faults(), 0u);
  EXPECT_EQ(blended.context().validation_faults(), 0u);
}

// The sampler's linear filter at the clamped UV (lavapipe's path) and the
// shader-side bilinear (four texelFetch, for devices without linear float
// filtering) are the same lookup: both agree with the CPU reference, and
// with each other far beyond the 50 dB bar (lavapipe filters float32
// textures with float weights).
TEST(RenderAgreement, SamplerAndShaderBilinearLookupsAgree) {
  auto ctx = runtime_test::test_context();
  std::vector<wtex::ImageF> frames;
  for (bool shader_bilinear : {false, true}) {
    ViewerOptions o = runtime_test::test_options();
    ViewerBenchOptions b;
    b.shader_bilinear = shader_bilinear;
    auto v = Viewer::open(*ctx, runtime_test::sphere_container(), o, b);
    ASSERT_TRUE(v.ok()) << v.error().message();
    EXPECT_EQ(v.value()->draw_lookup().rfind(shader_bilinear ? "shader" : "sampler", 0), 0u) << v.value()->draw_lookup();
    const ViewRequest req{std::nullopt, 47.0, 10.0, 4.5, 120, 90};
    expect_render_agrees(shader_bilinear ? "shader_bilinear" : "sampler_bilinear", *v.value(), req, RenderMode::Full);
    frames.push_back(v.value()->read_frame(true).value());
    EXPECT_EQ(v.value()->context().validation_faults(), 0u);
  }
  double se = 0, n = 0;
  for (size_t i = 0; i < frames[0].pixel_count(); ++i) {
    ASSERT_EQ(frames[0].data[4 * i + 3], frames[1].data[4 * i + 3]) << "same coverage";
    for (int k = 0; k < 3; ++k) se += std::pow(double(frames[0].data[4 * i + k]) - frames[1].data[4 * i + k], 2);
    n += 3;
  }
  const double mse = se / n;  // n > 0: 120x90 pixels
  const double psnr = mse > 0 ? 10 * std::log10(1.0 / mse) : 200.0;
  std::printf("[ render ] sampler vs shader bilinear: %.1f dB\n", psnr);
  EXPECT_GE(psnr, 90.0);
}

}  // namespace
