// The draw of an atlas whose faces have different patch sides
// (docs/container.md §2.3.1): the headless GPU render agrees with the CPU
// reference render, which clamps every lookup to the face's own side.
//
// The container is the test sphere (patch 8) with every odd face's patch
// shrunk to its 4x4 corner: corner UVs, blocks and albedo moved there, and
// the rest of that face's 8x8 cell filled with a bright albedo no lookup of
// a 4x4 patch may reach. A draw that clamped to the atlas's one side (8)
// would blend that albedo into the far edges of the small faces: the test
// checks the GPU frame is far from such a render, too.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "common/container/container_reader.h"
#include "common/container/container_writer.h"
#include "common/decode/decoded_parameters.h"
#include "runtime/cpu_reference_renderer.h"
#include "runtime_test_util.h"

namespace {
using namespace wtex::runtime;
namespace wc = wtex::container;
namespace fs = std::filesystem;

constexpr uint32_t kSmall = 4;
constexpr float kForbiddenAlbedo = 4.0f;  // far from the sphere's checker (0.3 .. 0.7)

bool small_face(uint32_t f) { return f % 2 == 1; }

// The sphere's albedo as Float32 texels, with the part of every small
// face's 8x8 cell outside its 4x4 patch set to kForbiddenAlbedo.
wc::DiffuseParams marked_albedo(const wc::ContainerView& c) {
  auto a = wtex::decode::decode_albedo(*c.diffuse);
  if (!a) throw std::runtime_error(a.error().message());
  wc::DiffuseParams d;
  d.codec = wc::DiffuseCodec::Float32;
  d.width = a->width;
  d.height = a->height;
  d.channels = 3;
  d.albedo = a->rgb;
  const uint32_t M = c.atlas.patch_size;
  for (uint32_t f = 0; f < c.atlas.face_count(); ++f) {
    if (!small_face(f)) continue;
    const wc::PatchOrigin o = c.atlas.origins[f];
    for (uint32_t y = 0; y < M; ++y)
      for (uint32_t x = 0; x < M; ++x)
        if (x >= kSmall || y >= kSmall)
          for (uint32_t ch = 0; ch < 3; ++ch) d.albedo[(size_t(o.y + y) * d.width + o.x + x) * 3 + ch] = kForbiddenAlbedo;
  }
  return d;
}

// The small faces' entries folded into their 4x4 corner (the writer
// refuses duplicates, so a folded index seen before is dropped).
wc::CoefficientSet folded_coefficients(const wc::ContainerView& c) {
  wc::CoefficientSet k = runtime_test::dequantized_coefficients(*c.coefficients);
  const wc::IndexLayout layout = wc::make_index_layout(k.axes).value();
  for (wc::CoefficientBlock& b : k.blocks) {
    if (!small_face(b.face)) continue;
    std::vector<uint32_t> indices;
    std::vector<float> values;
    for (size_t e = 0; e < b.indices.size(); ++e) {
      const wc::UnpackedIndex u = wc::unpack_index(layout, b.indices[e]);
      const uint32_t moved = wc::pack_index(layout, u.x % kSmall, u.y % kSmall, u.sample);
      if (std::find(indices.begin(), indices.end(), moved) != indices.end()) continue;
      indices.push_back(moved);
      values.push_back(b.values[e]);
    }
    b.indices = std::move(indices);
    b.values = std::move(values);
  }
  return k;
}

// The sphere with mixed sides; with `sides_ignored` the same mesh, UVs,
// albedo and blocks under a uniform atlas of side 8: what a draw that
// clamps to one frame-wide side would show.
fs::path mixed_sphere(bool sides_ignored) {
  const fs::path out = runtime_test::scratch() / (sides_ignored ? "mixed_sphere_uniform.wtex" : "mixed_sphere.wtex");
  if (fs::exists(out)) return out;
  auto file = wc::read_container(runtime_test::sphere_container());
  if (!file) throw std::runtime_error(file.error().message());
  const wc::ContainerView& c = file->view();
  wc::ContainerContents cc;
  cc.metadata = c.metadata;
  cc.mesh = c.mesh;
  cc.specular = c.specular;
  cc.diffuse = marked_albedo(c);
  cc.coefficients = folded_coefficients(c);
  std::vector<uint32_t> sides(c.atlas.face_count(), c.atlas.patch_size);
  const float W = float(c.atlas.width), H = float(c.atlas.height);
  for (uint32_t f = 0; f < sides.size(); ++f) {
    if (!small_face(f)) continue;
    sides[f] = kSmall;
    // Corner 0 at the origin, 1 at +x, 2 at +y, the face's own side away.
    const wc::PatchOrigin o = c.atlas.origins[f];
    float* uv = &cc.mesh.corner_uvs[6 * f];
    const float u0 = o.x / W, v0 = o.y / H, du = kSmall / W, dv = kSmall / H;  // W, H >= 1 (reader-checked)
    const float moved[6] = {u0, v0, u0 + du, v0, u0, v0 + dv};
    std::copy(moved, moved + 6, uv);
  }
  cc.atlas = sides_ignored ? c.atlas : wc::atlas_with_sides(c.atlas, sides).value();
  auto st = wc::write_container(out, cc);
  if (!st) throw std::runtime_error(out.string() + ": " + st.error().message());
  return out;
}

double psnr(const wtex::ImageF& gpu, const CpuRender& cpu, size_t* both, size_t* either) {
  double se = 0;
  *both = *either = 0;
  for (int y = 0; y < gpu.height; ++y)
    for (int x = 0; x < gpu.width; ++x) {
      const bool c = cpu.coverage.at(x, y, 0) > 0, g = gpu.at(x, y, 3) > 0.5f;
      *either += c || g;
      if (!(c && g)) continue;
      ++*both;
      for (int k = 0; k < 3; ++k) se += std::pow(double(gpu.at(x, y, k)) - cpu.color.at(x, y, k), 2);
    }
  const double mse = *both ? se / (3.0 * *both) : 0;  // guarded: no covered pixel gives mse 0
  return mse > 0 ? 10 * std::log10(1.0 / mse) : 200.0;
}

class MixedSideRender : public ::testing::TestWithParam<bool> {};  // shader bilinear, or the sampler's

TEST_P(MixedSideRender, AgreesWithTheCpuReferenceAndUsesEachFacesSide) {
  auto ctx = runtime_test::test_context();
  auto mixed = wc::read_container(mixed_sphere(false));
  auto uniform = wc::read_container(mixed_sphere(true));
  ASSERT_TRUE(mixed.ok() && uniform.ok());
  ASSERT_TRUE(mixed->view().atlas.mixed_sizes());
  ViewerBenchOptions b;
  b.shader_bilinear = GetParam();
  for (RenderMode mode : {RenderMode::Full, RenderMode::Model}) {
    ViewerOptions o = runtime_test::test_options();
    o.mode = mode;
    auto v = Viewer::open(*ctx, mixed_sphere(false), o, b);
    ASSERT_TRUE(v.ok()) << v.error().message();
    for (const ViewRequest& req : {ViewRequest{5u, {}, {}, {}, 0, 0}, ViewRequest{std::nullopt, 47.0, 10.0, 3.0, 200, 150}}) {
      auto s = setup_view(v.value()->container(), req);
      ASSERT_TRUE(s.ok()) << s.error().message();
      auto t = v.value()->render(s.value());
      ASSERT_TRUE(t.ok()) << t.error().message();
      auto gpu = v.value()->read_frame(true);
      ASSERT_TRUE(gpu.ok());
      auto cpu = render_cpu_reference(mixed->view(), s.value(), mode, 1.0);
      ASSERT_TRUE(cpu.ok()) << cpu.error().message();
      size_t both = 0, either = 0;
      const double db = psnr(gpu.value(), cpu.value(), &both, &either);
      std::printf("[ render ] mixed sides, mode %d: %.1f dB over %zu pixels\n", int(mode), db, both);
      EXPECT_GT(both, 3000u);
      EXPECT_GE(double(both), 0.97 * double(either)) << "coverage differs beyond silhouette pixels";
      EXPECT_GE(db, 50.0);
      // The render that clamps the small faces to side 8 reads the
      // forbidden albedo at their far edges: the frame must be far from it.
      if (mode == RenderMode::Model) {
        auto ignored = render_cpu_reference(uniform->view(), s.value(), RenderMode::Model, 1.0);
        ASSERT_TRUE(ignored.ok()) << ignored.error().message();
        const double db_ignored = psnr(gpu.value(), ignored.value(), &both, &either);
        std::printf("[ render ] against the side-ignoring render: %.1f dB\n", db_ignored);
        EXPECT_LT(db_ignored, 35.0) << "the frame is as close to the side-ignoring render";
      }
    }
    EXPECT_EQ(v.value()->context().validation_faults(), 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(Lookup, MixedSideRender, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "shader_bilinear" : "sampler"; });

// Drawn in chunks (a mesh above one binding, forced small here), each
// chunk binds its own faces' sides: the frame equals the whole mesh's.
TEST(MixedSideRender, ChunkedDrawKeepsEachFacesSide) {
  auto ctx = runtime_test::test_context();
  wtex::ImageF frames[2];
  for (int k = 0; k < 2; ++k) {
    ViewerOptions o = runtime_test::test_options();
    o.frame_format = FrameFormat::Float;
    ViewerBenchOptions b;
    if (k == 1) b.mesh_binding_bytes = 4096;
    auto v = Viewer::open(*ctx, mixed_sphere(false), o, b);
    ASSERT_TRUE(v.ok()) << v.error().message();
    EXPECT_EQ(v.value()->mesh_parts(), k == 1 ? 4u : 1u);
    auto s = setup_view(v.value()->container(), ViewRequest{std::nullopt, 47.0, 10.0, 3.0, 200, 150});
    ASSERT_TRUE(s.ok()) << s.error().message();
    ASSERT_TRUE(v.value()->render(s.value()).ok());
    frames[k] = v.value()->read_frame(true).value();
    EXPECT_EQ(v.value()->context().validation_faults(), 0u);
  }
  ASSERT_EQ(frames[0].data, frames[1].data);
}

// wtex-view --headless draws the mixed container and writes its frame.
TEST(MixedSideRender, WtexViewHeadlessDrawsIt) {
  runtime_test::select_lavapipe();
  const fs::path out = runtime_test::scratch() / "mixed_sphere_view3.png";
  fs::remove(out);
  std::string log;
  ASSERT_EQ(runtime_test::run(runtime_test::bin("wtex-view").string() + " --validation " + mixed_sphere(false).string() +
                                  " --headless --out " + out.string() + " --view-index 3",
                              &log),
            0)
      << log;
  EXPECT_GT(fs::file_size(out), 100u);
}

}  // namespace
