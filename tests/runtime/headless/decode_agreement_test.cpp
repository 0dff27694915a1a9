// GPU residual atlas vs the CPU reference decode (BlockDecoder, blended over
// the interpolation weights) within 1e-4 absolute, at sampled and
// interpolated views and several budgets, with validation on.
#include <cmath>

#include <gtest/gtest.h>

#include "common/container/container_reader.h"
#include "runtime/cpu_reference_renderer.h"
#include "runtime/gpu_container.h"
#include "runtime/residual_decoder.h"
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

// A binding size that splits the container's grouped fp32 entries (8
// bytes each) into about five chunks, and still holds its largest block.
// A binding limit that holds one packed atlas slot (rows of RGBA32F texels
// plus the padding can_alias_residual allows) but not the two slots.
uint64_t one_slot_binding_bytes(const std::string& path) {
  auto c = wtex::container::read_container(path);
  EXPECT_TRUE(c.ok());
  if (!c.ok()) return 0;
  const uint64_t w = c->view().atlas.width, h = c->view().atlas.height;
  const uint64_t bytes = (w * 16 + 256) * h;
  EXPECT_LT(bytes, 2 * w * h * 16) << "the limit must be below the whole packed atlas";
  return bytes;
}

uint64_t split_binding_bytes(const std::string& path) {
  auto c = wtex::container::read_container(path);
  EXPECT_TRUE(c.ok());
  if (!c.ok()) return 0;
  const auto& cv = *c->view().coefficients;
  uint64_t largest = 0;
  for (size_t b = 0; b < cv.block_count(); ++b) largest = std::max<uint64_t>(largest, cv.block(b).entry_count);
  return std::max(largest, cv.entry_count() / 5) * 8;
}

// Every decode path: separable blocks (patch_decode.comp, its unrolled build
// for 3 levels and its loop build for 2, entries grouped by sample or raw)
// and Mallat blocks
// (residual_decode.comp with whole n-D synthesis rows).
class DecodeAgreement : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    ctx = runtime_test::test_context();
    ViewerOptions o = runtime_test::test_options();
    ViewerBenchOptions b;
    o.cull_back_faces = false;  // the whole atlas is compared
    // "separable_raw": the same container through the ungrouped fallback;
    // "separable_split": its grouped entries split across storage bindings;
    // "separable_image" / "mallat_image": the tiled R32F atlas written with
    // imageStore (what a GPU runs; lavapipe otherwise gets the packed linear
    // RGBA32F atlas and buffer stores).
    // "separable_window": the packed atlas with a binding limit that holds
    // one slot but not the whole atlas (the decode binds a slot's window).
    const bool split = GetParam() == "separable_split";
    const bool window = GetParam() == "separable_window";
    const bool image = GetParam() == "separable_image" || GetParam() == "mallat_image";
    const bool mallat = GetParam() == "mallat" || GetParam() == "mallat_image";
    const std::string container =
        mallat ? "mallat" : GetParam() == "separable_raw" || split || image || window ? "separable" : GetParam();
    b.alias_residual_atlas = !image;
    b.group_entries_by_sample = GetParam() != "separable_raw";
    if (split) b.coefficient_binding_bytes = split_binding_bytes(runtime_test::sphere_container(container));
    if (window) b.atlas_binding_bytes = one_slot_binding_bytes(runtime_test::sphere_container(container));
    auto v = Viewer::open(*ctx, runtime_test::sphere_container(container), o, b);
    ASSERT_TRUE(v.ok()) << v.error().message();
    viewer = std::move(v.value());
    const bool separable =
        viewer->container().coefficients->decomposition() == wtex::container::BlockDecomposition::Separable;
    ASSERT_EQ(separable, !mallat);
    const std::string expected_path = mallat                          ? "mallat (n-D table)"
                                      : GetParam() == "separable_l2"  ? "separable (loop, grouped)"
                                      : GetParam() == "separable_raw" ? "separable (unrolled, raw entries)"
                                                                      : "separable (unrolled, grouped)";
    if (split) ASSERT_EQ(viewer->decode_path().substr(0, 29), "separable (unrolled, grouped,");
    else ASSERT_EQ(viewer->decode_path(), expected_path);
    ASSERT_EQ(viewer->atlas_writes(), image ? "imageStore" : "buffer stores (packed linear atlas)");
  }
  void TearDown() override {
    if (viewer) {
      EXPECT_EQ(viewer->context().validation_faults(), 0u);
    }
  }
  std::unique_ptr<Context> ctx;  // before the viewer: it outlives it
  std::unique_ptr<Viewer> viewer;
};

TEST_P(DecodeAgreement, SampledViewsAllBudgets) {
  for (double budget : {1.0, 0.5, 0.1})
    for (uint32_t g : {0u, 13u, 35u}) expect_atlas_agrees(*viewer, {{g, 1.0f}}, budget);
}

TEST_P(DecodeAgreement, InterpolatedViews) {
  const auto& axes = viewer->container().metadata.sampling_axes;
  for (double pos : {37.0, 355.0, 123.4}) {
    auto w = wtex::decode::interpolation_weights(axes, {pos});
    ASSERT_TRUE(w.ok());
    ASSERT_EQ(w->size(), 2u);
    for (double budget : {1.0, 0.3}) expect_atlas_agrees(*viewer, w.value(), budget);
  }
}

// Atlas slots (Viewer::render): a view between the same two grid samples
// reuses both decoded samples and only reweights them; the next pair of
// samples decodes the one sample no slot holds. The summed atlas agrees
// with the CPU's blended decode throughout.
TEST_P(DecodeAgreement, ViewsBetweenTheSameSamplesReuseTheirSlots) {
  if (GetParam().starts_with("mallat")) GTEST_SKIP() << "the Mallat path decodes each view's blend into one slot";
  const auto& axes = viewer->container().metadata.sampling_axes;
  ViewSetup s = setup_view(viewer->container(), ViewRequest{0u, {}, {}, {}, 32, 32}).value();
  auto frame_at = [&](double pos) {
    s.weights = wtex::decode::interpolation_weights(axes, {pos}).value();
    auto t = viewer->render(s);
    EXPECT_TRUE(t.ok());
    auto gpu = viewer->read_residual_atlas().value();
    auto cpu = decode_residual_atlas_cpu(viewer->container(), s.weights, 1.0).value();
    double max_err = 0;
    for (size_t i = 0; i < cpu.size(); ++i) max_err = std::max(max_err, double(std::abs(gpu[i] - cpu[i])));
    EXPECT_LE(max_err, 1e-4) << "at " << pos;
    return t.ok() ? t.value() : FrameTimings{};
  };
  const uint32_t blocks = viewer->container().coefficients->block_count();
  const FrameTimings jump = frame_at(31.0);
  EXPECT_EQ(jump.decodes, 1u) << "a jump decodes the view's blend once";
  EXPECT_EQ(jump.decoded_blocks, uint64_t(blocks));
  const FrameTimings apart = frame_at(33.0);
  EXPECT_EQ(apart.decodes, 2u) << "moving between the same samples decodes them apart";
  EXPECT_EQ(apart.decoded_blocks, 2ull * blocks);
  const FrameTimings same_pair = frame_at(38.5);
  EXPECT_FALSE(same_pair.decoded);
  EXPECT_EQ(same_pair.decodes, 0u);
  const FrameTimings next_pair = frame_at(44.0);
  EXPECT_EQ(next_pair.decodes, 1u) << "one of the two samples is still in a slot";
  EXPECT_EQ(next_pair.decoded_blocks, uint64_t(blocks));
  const FrameTimings sampled = frame_at(40.0);  // exactly on the sample both pairs share
  EXPECT_EQ(sampled.decodes, 0u);
}

TEST_P(DecodeAgreement, SmallerBudgetIsACoarserDecode) {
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

TEST(DecodeCulling, FrontPatchesAgreeAndBackPatchesAreSkipped) {
  auto ctx = runtime_test::test_context();
  ViewerOptions o = runtime_test::test_options();
  ViewerBenchOptions b;
  o.cull_back_faces = true;
  auto vr = Viewer::open(*ctx, runtime_test::sphere_container("separable"), o, b);
  ASSERT_TRUE(vr.ok()) << vr.error().message();
  Viewer& v = *vr.value();
  ViewSetup s = setup_view(v.container(), ViewRequest{4u, {}, {}, {}, 32, 32}).value();
  ASSERT_TRUE(v.render(s).value().decoded);
  auto gpu = v.read_residual_atlas().value();
  auto cpu = decode_residual_atlas_cpu(v.container(), s.weights, 1.0).value();
  const PatchCulling culling(v.container());
  const auto visible = culling.visible_blocks(s.camera_position);
  const auto& cv = *v.container().coefficients;
  ASSERT_GT(visible.size(), cv.block_count() / 4);
  ASSERT_LT(visible.size(), cv.block_count() * 3 / 4) << "a sphere seen from outside hides about half its faces";
  std::vector<bool> decoded(cv.block_count(), false);
  for (uint32_t b : visible) decoded[b] = true;
  const uint32_t W = v.container().atlas.width, H = v.container().atlas.height, m = v.container().atlas.patch_size;
  double err_front = 0, max_back = 0, max_cpu_back = 0;
  for (size_t b = 0; b < cv.block_count(); ++b) {
    const auto info = cv.block(b);
    const auto origin = v.container().atlas.origins[info.face];
    for (uint32_t x = 0; x < m; ++x)
      for (uint32_t y = 0; y < m; ++y) {
        const size_t i = (size_t(info.channel) * H + origin.y + y) * W + origin.x + x;
        if (decoded[b]) err_front = std::max(err_front, double(std::abs(gpu[i] - cpu[i])));
        else {
          max_back = std::max(max_back, double(std::abs(gpu[i])));
          max_cpu_back = std::max(max_cpu_back, double(std::abs(cpu[i])));
        }
      }
  }
  EXPECT_LE(err_front, 1e-4);
  EXPECT_EQ(max_back, 0.0) << "culled patches were never decoded, so they hold the initial zero";
  EXPECT_GT(max_cpu_back, 1e-3) << "the culled patches do have a residual";
  // The same view from the far side decodes the other half.
  ViewSetup back = setup_view(v.container(), ViewRequest{22u, {}, {}, {}, 32, 32}).value();
  EXPECT_NE(culling.visible_blocks(back.camera_position), visible);
  EXPECT_EQ(v.context().validation_faults(), 0u);
}

// Split entries with culling: each chunk's dispatch decodes only its own
// visible blocks, and the atlas equals the unsplit decode's, fp32 and fp16.
TEST(DecodeSplit, CulledSplitDecodeEqualsTheUnsplitOne) {
  auto ctx = runtime_test::test_context();
  const std::string path = runtime_test::sphere_container("separable");
  for (DecodePrecision precision : {DecodePrecision::Fp32, DecodePrecision::Fp16}) {
    ViewerOptions o = runtime_test::test_options();
    ViewerBenchOptions b;
    o.cull_back_faces = true;
    o.precision = precision;
    auto whole = Viewer::open(*ctx, path, o, b);
    ASSERT_TRUE(whole.ok()) << whole.error().message();
    b.coefficient_binding_bytes = split_binding_bytes(path) / (precision == DecodePrecision::Fp16 ? 2 : 1);
    auto split = Viewer::open(*ctx, path, o, b);
    ASSERT_TRUE(split.ok()) << split.error().message();
    EXPECT_NE(split.value()->decode_path().find(" bindings)"), std::string::npos) << split.value()->decode_path();
    for (uint32_t view : {4u, 22u}) {
      ViewSetup s = setup_view(whole.value()->container(), ViewRequest{view, {}, {}, {}, 32, 32}).value();
      ASSERT_TRUE(whole.value()->render(s).value().decoded);
      ASSERT_TRUE(split.value()->render(s).value().decoded);
      auto a = whole.value()->read_residual_atlas().value();
      auto b = split.value()->read_residual_atlas().value();
      ASSERT_EQ(a.size(), b.size());
      double max_diff = 0, max_abs = 0;
      for (size_t i = 0; i < a.size(); ++i) {
        max_diff = std::max(max_diff, double(std::abs(a[i] - b[i])));
        max_abs = std::max(max_abs, double(std::abs(a[i])));
      }
      EXPECT_EQ(max_diff, 0.0) << "view " << view << ": the same sums in the same order";
      EXPECT_GT(max_abs, 1e-3);
    }
    EXPECT_EQ(whole.value()->context().validation_faults(), 0u);
    EXPECT_EQ(split.value()->context().validation_faults(), 0u);
  }
}

// Raw entries are never split: above one binding they are not uploaded, and
// the paths that read them (the ungrouped fallback, Mallat) refuse the
// container with its name, while the grouped path splits its own copy.
TEST(DecodeSplit, RawEntriesAboveOneBindingAreRefusedNotSplit) {
  auto ctx = runtime_test::test_context();
  for (const std::string variant : {"separable", "mallat"}) {
    const std::string path = runtime_test::sphere_container(variant);
    ViewerOptions o = runtime_test::test_options();
    ViewerBenchOptions b;
    b.coefficient_binding_bytes = split_binding_bytes(path);
    b.group_entries_by_sample = false;
    auto refused = Viewer::open(*ctx, path, o, b);
    ASSERT_FALSE(refused.ok()) << variant;
    EXPECT_EQ(refused.error().code(), wtex::ErrorCode::LimitExceeded) << variant;
    const std::string message = refused.error().message();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("exceed one storage binding"), std::string::npos) << message;
    if (variant == "separable") {
      b.group_entries_by_sample = true;
      auto grouped = Viewer::open(*ctx, path, o, b);
      ASSERT_TRUE(grouped.ok()) << grouped.error().message();
      EXPECT_NE(grouped.value()->decode_path().find(" bindings)"), std::string::npos);
    }
  }
}

// The grouped decode reads its own copies of the entries and block records,
// so the raw ones are not uploaded for it (placeholders of at most 16
// bytes); the ungrouped decode gets them whole, and refuses a GPU container
// uploaded without them instead of reading a placeholder.
TEST(DecodeSplit, GroupedDecodeUploadsNoRawCoefficients) {
  const std::string path = runtime_test::sphere_container("separable");
  auto c = wtex::container::read_container(path);
  ASSERT_TRUE(c.ok()) << c.error().message();
  const wtex::container::CoefficientsView& cv = *c->view().coefficients;
  auto ctx = Context::create(runtime_test::test_context_options());
  ASSERT_TRUE(ctx.ok()) << ctx.error().message();
  UploadOptions up;
  auto whole = upload_container(*ctx.value(), c->view(), path, up);
  ASSERT_TRUE(whole.ok()) << whole.error().message();
  EXPECT_EQ(whole->entries.size, cv.entry_bytes().size());
  EXPECT_EQ(whole->blocks.size, cv.block_table_bytes().size());
  EXPECT_GT(cv.entry_bytes().size(), 16u);
  up.raw_coefficients = false;
  auto lean = upload_container(*ctx.value(), c->view(), path, up);
  ASSERT_TRUE(lean.ok()) << lean.error().message();
  EXPECT_LE(lean->entries.size, 16u);
  EXPECT_LE(lean->blocks.size, 16u);
  EXPECT_FALSE(lean->raw_coefficients);
  auto grouped = ResidualDecoder::create(*ctx.value(), lean.value(), c->view(), DecoderOptions{true});
  EXPECT_TRUE(grouped.ok()) << grouped.error().message();
  auto ungrouped = ResidualDecoder::create(*ctx.value(), lean.value(), c->view(), DecoderOptions{false});
  ASSERT_FALSE(ungrouped.ok());
  EXPECT_NE(ungrouped.error().message().find("were not uploaded"), std::string::npos) << ungrouped.error().message();
  EXPECT_EQ(ctx.value()->validation_faults(), 0u);
  // The viewer uploads them only for a decode that reads them.
  ViewerOptions o = runtime_test::test_options();
  ViewerBenchOptions b;
  auto v = Viewer::open(*ctx.value(), path, o, b);
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_FALSE(v.value()->raw_coefficients_uploaded()) << v.value()->decode_path();
  b.group_entries_by_sample = false;
  v = Viewer::open(*ctx.value(), path, o, b);
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_TRUE(v.value()->raw_coefficients_uploaded()) << v.value()->decode_path();
  v = Viewer::open(*ctx.value(), runtime_test::sphere_container("mallat"), runtime_test::test_options());
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_TRUE(v.value()->raw_coefficients_uploaded()) << v.value()->decode_path();
}

// A block table above one binding: the grouped decode binds each chunk's
// own block records and still agrees with the CPU at sampled and blended
// views and two budgets; the ungrouped path, which reads the whole table
// in one binding, refuses the container and says why.
// A packed atlas slot above the binding limit: the tiled atlas instead,
// said by atlas_writes(), and the decode still agrees.
TEST(DecodeSplit, PackedAtlasSlotAboveOneBindingGetsTheTiledAtlas) {
  auto ctx = runtime_test::test_context();
  const std::string path = runtime_test::sphere_container("separable");
  ViewerOptions o = runtime_test::test_options();
  ViewerBenchOptions b;
  o.cull_back_faces = false;
  b.atlas_binding_bytes = one_slot_binding_bytes(path) / 2;
  auto v = Viewer::open(*ctx, path, o, b);
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_EQ(v.value()->atlas_writes(), "imageStore");
  expect_atlas_agrees(*v.value(), {{3u, 1.0f}}, 1.0);
  EXPECT_EQ(v.value()->context().validation_faults(), 0u);
}

TEST(DecodeSplit, BlockTableAboveOneBindingIsSplitForTheGroupedDecode) {
  auto ctx = runtime_test::test_context();
  const std::string path = runtime_test::sphere_container("separable_sparse");
  auto c = wtex::container::read_container(path);
  ASSERT_TRUE(c.ok()) << c.error().message();
  const auto& cv = *c->view().coefficients;
  uint64_t largest = 0;
  for (size_t b = 0; b < cv.block_count(); ++b) largest = std::max<uint64_t>(largest, cv.block(b).entry_count);
  const uint64_t binding = cv.block_table_bytes().size() / 2;
  ASSERT_GE(binding, largest * 8) << "the sphere's largest block must fit the test's binding";
  ViewerOptions o = runtime_test::test_options();
  ViewerBenchOptions b;
  o.cull_back_faces = false;  // the whole atlas is compared
  b.coefficient_binding_bytes = binding;
  {
    auto v = Viewer::open(*ctx, path, o, b);
    ASSERT_TRUE(v.ok()) << v.error().message();
    EXPECT_NE(v.value()->decode_path().find(" bindings)"), std::string::npos) << v.value()->decode_path();
    for (double budget : {1.0, 0.3}) {
      expect_atlas_agrees(*v.value(), {{0u, 1.0f}}, budget);
      expect_atlas_agrees(*v.value(), {{13u, 0.25f}, {14u, 0.75f}}, budget);
    }
    EXPECT_EQ(v.value()->context().validation_faults(), 0u);
  }
  b.group_entries_by_sample = false;
  auto refused = Viewer::open(*ctx, path, o, b);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().code(), wtex::ErrorCode::LimitExceeded);
  const std::string message = refused.error().message();
  EXPECT_NE(message.find(path), std::string::npos) << message;
  ASSERT_LE(cv.entry_bytes().size(), binding) << "the raw entries must fit, so that the table is what is refused";
  EXPECT_NE(message.find("the coefficient block table"), std::string::npos) << message;
  EXPECT_NE(message.find("exceed one storage binding"), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Decompositions, DecodeAgreement,
                         ::testing::Values("separable", "separable_l2", "separable_raw", "separable_split",
                                           "separable_image", "separable_window", "mallat", "mallat_image"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
