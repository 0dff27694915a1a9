// The separable GPU decode of an atlas whose faces have different patch
// sides (docs/container.md §2.3.1): one pipeline per side, and the
// residual atlas agrees with the CPU reference decode within 1e-4 (the
// draw of such an atlas: mixed_side_render_test.cpp).
#include <cmath>
#include <cstring>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "common/container/container_reader.h"
#include "common/container/container_writer.h"
#include "runtime/cpu_reference_renderer.h"
#include "runtime/gpu_container.h"
#include "runtime/residual_decoder.h"
#include "runtime/vk_resources.h"
#include "runtime_test_util.h"

namespace {
using namespace wtex::runtime;
namespace wc = wtex::container;
namespace fs = std::filesystem;

// Six faces in the z = 0 plane with patch sides 8, 4, 2, 8, 4, 2 in a
// 24x8 atlas (two 8x8 cells, then 4x4 and 2x2 patches in the third), one
// periodic axis of 36 views, and random quantized entries of every
// (face, channel) block inside its face's patch. Built in memory: no
// simulate or encode run, so the test stays small.
const std::vector<uint32_t> kSides = {8, 4, 2, 8, 4, 2};
const std::vector<wc::PatchOrigin> kOrigins = {{0, 0}, {16, 0}, {16, 4}, {8, 0}, {20, 0}, {18, 4}};

wc::ContainerContents mixed_contents() {
  wc::ContainerContents c;
  c.metadata.method = "wavelet-texture";
  wc::SamplingAxis turntable{"turntable", "deg", true, {}};
  for (int i = 0; i < 36; ++i) turntable.values.push_back(10.0 * i);
  c.metadata.sampling_axes = {turntable};
  const uint32_t faces = static_cast<uint32_t>(kSides.size());
  c.mesh.vertex_count = 3 * faces;
  wc::AtlasLayout base;
  base.width = 24;
  base.height = 8;
  base.origins = kOrigins;
  base.face_flags.assign(faces, 0);
  c.atlas = wc::atlas_with_sides(base, kSides).value();
  for (uint32_t f = 0; f < faces; ++f) {
    const float x0 = static_cast<float>(f);
    c.mesh.positions.insert(c.mesh.positions.end(), {x0, 0, 0, x0 + 1, 0, 0, x0, 1, 0});
    for (int k = 0; k < 3; ++k) c.mesh.normals.insert(c.mesh.normals.end(), {0, 0, 1});
    c.mesh.indices.insert(c.mesh.indices.end(), {3 * f, 3 * f + 1, 3 * f + 2});
    // Corner 0 at the origin, 1 at +x, 2 at +y, each the face's own side away.
    const float u = float(kOrigins[f].x) / 24, v = float(kOrigins[f].y) / 8, du = float(kSides[f]) / 24,
                dv = float(kSides[f]) / 8;
    c.mesh.corner_uvs.insert(c.mesh.corner_uvs.end(), {u, v, u + du, v, u, v + dv});
  }
  wc::CoefficientSet k;
  k.encoding = wc::EntryEncoding::QuantizedInt32;
  k.channels = 3;
  k.decomposition = wc::BlockDecomposition::Separable;
  k.axes = {{8, 8, 3, wc::WaveletId::Db2, true, wc::PaddingMode::None},
            {8, 8, 3, wc::WaveletId::Db2, true, wc::PaddingMode::None},
            {36, 36, 2, wc::WaveletId::Db2, true, wc::PaddingMode::None}};
  const wc::IndexLayout layout = wc::make_index_layout(k.axes).value();
  std::mt19937 rng(22);
  for (uint32_t f = 0; f < faces; ++f)
    for (uint32_t ch = 0; ch < 3; ++ch) {
      wc::CoefficientBlock b;
      b.face = f;
      b.channel = ch;
      b.scale = 1e-3f;
      const uint32_t m = kSides[f];
      std::set<uint32_t> used;
      while (used.size() < std::min<size_t>(60, size_t(m) * m * 36 / 2)) {
        const uint32_t x = rng() % m, y = rng() % m, sample = rng() % 36;
        used.insert(wc::pack_index(layout, x, y, sample));
      }
      for (uint32_t i : used) {
        b.indices.push_back(i);
        b.quantized.push_back(static_cast<int32_t>(rng() % 2001) - 1000);
      }
      k.blocks.push_back(std::move(b));
    }
  c.coefficients = std::move(k);
  return c;
}

fs::path mixed_container_file() {
  const fs::path out = runtime_test::scratch() / "mixed_sides.wtex";
  if (fs::exists(out)) return out;
  auto st = wc::write_container(out, mixed_contents());
  if (!st) throw std::runtime_error(st.error().message());
  return out;
}

// Slot 0 of the residual atlas, channel-major (3 layers of width × height).
std::vector<float> read_slot0(const Context& ctx, const GpuContainer& gpu) {
  const bool packed = gpu.residual_aliased;
  auto bytes = read_image(ctx, gpu.residual, packed ? 16 : 4, VK_IMAGE_LAYOUT_GENERAL);
  EXPECT_TRUE(bytes.ok());
  if (!bytes) return {};
  std::vector<float> texels(bytes->size() / 4);
  std::memcpy(texels.data(), bytes->data(), bytes->size());
  const size_t n = size_t(gpu.residual.width) * gpu.residual.height;
  std::vector<float> out(3 * n);
  for (size_t c = 0; c < 3; ++c)
    for (size_t i = 0; i < n; ++i) out[c * n + i] = packed ? texels[4 * i + c] : texels[c * n + i];
  return out;
}

class MixedSideGpuDecode : public ::testing::TestWithParam<bool> {};  // entries grouped by sample, or raw

TEST_P(MixedSideGpuDecode, AgreesWithTheCpuDecode) {
  auto ctx = runtime_test::test_context();
  auto file = wc::read_container(mixed_container_file());
  ASSERT_TRUE(file.ok()) << file.error().message();
  const wc::ContainerView& c = file->view();
  ASSERT_TRUE(c.atlas.mixed_sizes());
  auto gpu = upload_container(*ctx, c, "mixed_sides.wtex");
  ASSERT_TRUE(gpu.ok()) << gpu.error().message();
  DecoderOptions o;
  o.group_by_sample = GetParam();
  auto decoder = ResidualDecoder::create(*ctx, *gpu, c, o);
  ASSERT_TRUE(decoder.ok()) << decoder.error().message();
  // The 8x8 pass runs the unrolled build, the 4x4 and 2x2 passes the loop build.
  EXPECT_EQ((*decoder)->describe(), GetParam() ? "separable (loop, grouped)" : "separable (loop, raw entries)");
  for (double budget : {1.0, 0.3}) {
    const std::vector<wtex::decode::GridWeight> weights{{13u, 0.75f}, {14u, 0.25f}};
    ASSERT_TRUE((*decoder)->set_budget(budget).ok());
    ASSERT_TRUE((*decoder)->prepare(0, weights, std::nullopt).ok());
    ASSERT_TRUE(ctx->submit_and_wait([&](VkCommandBuffer cb) { (*decoder)->record(cb); }).ok());
    const std::vector<float> gpu_atlas = read_slot0(*ctx, *gpu);
    auto cpu = decode_residual_atlas_cpu(c, weights, budget);
    ASSERT_TRUE(cpu.ok()) << cpu.error().message();
    ASSERT_EQ(gpu_atlas.size(), cpu->size());
    double max_err = 0, small_face_abs = 0;
    const uint32_t W = c.atlas.width, H = c.atlas.height;
    for (size_t i = 0; i < cpu->size(); ++i) max_err = std::max(max_err, double(std::abs(gpu_atlas[i] - (*cpu)[i])));
    // The faces below the largest side decode to something, and no texel
    // outside every patch is written.
    size_t leaks = 0;
    for (uint32_t f = 0; f < kSides.size(); ++f) {
      if (kSides[f] == 8) continue;
      for (uint32_t y = 0; y < kSides[f]; ++y)
        for (uint32_t x = 0; x < kSides[f]; ++x) {
          const float v = gpu_atlas[size_t(kOrigins[f].y + y) * W + kOrigins[f].x + x];
          small_face_abs = std::max(small_face_abs, double(std::abs(v)));
        }
    }
    // Texels of the third cell no patch covers: (16..23, 6..7) and (20..23, 4..5).
    for (uint32_t y = 4; y < 8; ++y)
      for (uint32_t x = 16; x < 24; ++x)
        if (y >= 6 || x >= 20) leaks += gpu_atlas[size_t(y) * W + x] != 0.0f;
    EXPECT_EQ(leaks, 0u) << "texels outside every patch were written";
    EXPECT_LE(max_err, 1e-4) << "budget " << budget << " (atlas " << W << "x" << H << ")";
    EXPECT_GT(small_face_abs, 1e-3) << "the smaller faces' residual is not trivially zero";
  }
  EXPECT_EQ(ctx->validation_faults(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Entries, MixedSideGpuDecode, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "grouped" : "raw"; });

}  // namespace
