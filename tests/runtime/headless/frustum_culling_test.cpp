// The decode skips the faces wholly outside the view's frustum as well as
// the back faces (runtime/patch_culling.h): a close view of the sphere
// decodes fewer blocks and shows exactly the frame of back-face culling
// alone, through an orbit whose faces enter and leave the frustum.
#include <gtest/gtest.h>

#include "runtime/patch_culling.h"
#include "runtime_test_util.h"

namespace {
using namespace wtex::runtime;

TEST(DecodeCulling, FacesOutsideTheFrustumAreSkippedAndTheFrameIsUnchanged) {
  auto ctx = runtime_test::test_context();
  std::unique_ptr<Viewer> viewers[2];  // frustum culling on, off
  for (int k = 0; k < 2; ++k) {
    ViewerOptions o = runtime_test::test_options();
    o.frame_format = FrameFormat::Float;
    ViewerBenchOptions b;
    b.frustum_culling = k == 0;
    auto v = Viewer::open(*ctx, runtime_test::sphere_container(), o, b);
    ASSERT_TRUE(v.ok()) << v.error().message();
    viewers[k] = std::move(v.value());
  }
  const PatchCulling culling(viewers[0]->container());
  // 0.6 units from the sphere's surface: the 40° camera sees a part of it.
  for (double azimuth : {30.0, 33.0, 80.0, 200.0}) {
    const ViewRequest req{std::nullopt, azimuth, 10.0, 1.6, 120, 90};
    auto s = setup_view(viewers[0]->container(), req);
    ASSERT_TRUE(s.ok()) << s.error().message();
    const size_t in_frustum = culling.visible_blocks(s.value()).size();
    const size_t front = culling.visible_blocks(s->camera_position).size();
    EXPECT_LT(in_frustum, front * 3 / 4) << "azimuth " << azimuth << ": the close view should leave out faces";
    EXPECT_GT(in_frustum, 0u);
    wtex::ImageF frames[2];
    for (int k = 0; k < 2; ++k) {
      auto t = viewers[k]->render(s.value());
      ASSERT_TRUE(t.ok()) << t.error().message();
      auto f = viewers[k]->read_frame(true);
      ASSERT_TRUE(f.ok());
      frames[k] = std::move(f.value());
    }
    size_t covered = 0;
    for (size_t i = 0; i < frames[0].pixel_count(); ++i) covered += frames[0].data[4 * i + 3] > 0.5f;
    EXPECT_GT(covered, frames[0].pixel_count() / 2) << "azimuth " << azimuth;
    ASSERT_EQ(frames[0].data, frames[1].data) << "azimuth " << azimuth;
  }
  for (auto& v : viewers) EXPECT_EQ(v->context().validation_faults(), 0u);
}

// A view from far away keeps every front face: nothing lies outside.
TEST(DecodeCulling, AWholeObjectViewKeepsEveryFrontFace) {
  auto file = wtex::container::read_container(runtime_test::sphere_container());
  ASSERT_TRUE(file.ok()) << file.error().message();
  const PatchCulling culling(file->view());
  auto s = setup_view(file->view(), ViewRequest{5u, {}, {}, {}, 0, 0});
  ASSERT_TRUE(s.ok()) << s.error().message();
  EXPECT_EQ(culling.visible_blocks(s.value()), culling.visible_blocks(s->camera_position));
}

}  // namespace
