// project_box: the rectangle the draw clears and renders must hold every
// pixel of the mesh, and falls back to the whole frame when it cannot.
#include "runtime/screen_rect.h"

#include <random>

#include <gtest/gtest.h>

namespace {
using wtex::runtime::PixelRect;

// Camera at the origin looking down +z (x right, y down), as setup_view's
// OpenCV camera: u = fx x/z + cx, mapped to Vulkan clip space. Column-major.
struct Camera {
  float m[16] = {};
  uint32_t width = 320, height = 240;
  Camera() {
    const double fx = 300, fy = 300, cx = 160, cy = 120, n = 0.1, f = 100;
    const double rows[4][4] = {{2 * fx / width, 0, 2 * cx / width - 1, 0},
                               {0, 2 * fy / height, 2 * cy / height - 1, 0},
                               {0, 0, f / (f - n), -f * n / (f - n)},
                               {0, 0, 1, 0}};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m[c * 4 + r] = float(rows[r][c]);
  }
  // Pixel position of a point (x, y, z > 0).
  std::array<double, 2> pixel(double x, double y, double z) const {
    return {(x / z * 300 + 160), (y / z * 300 + 120)};
  }
};

TEST(ScreenRect, HoldsEveryPointOfTheBox) {
  const Camera cam;
  const std::array<float, 3> lo{-0.4f, -0.3f, 2.0f}, hi{0.3f, 0.5f, 3.0f};
  const PixelRect r = wtex::runtime::project_box(cam.m, lo, hi, cam.width, cam.height);
  ASSERT_FALSE(r.empty());
  EXPECT_LT(r.area(), uint64_t(cam.width) * cam.height / 2) << "a box this small covers less than half the frame";
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 2000; ++i) {
    const double x = lo[0] + (hi[0] - lo[0]) * u(rng), y = lo[1] + (hi[1] - lo[1]) * u(rng),
                 z = lo[2] + (hi[2] - lo[2]) * u(rng);
    const auto p = cam.pixel(x, y, z);
    EXPECT_GE(p[0], double(r.x0));
    EXPECT_LE(p[0], double(r.x1));
    EXPECT_GE(p[1], double(r.y0));
    EXPECT_LE(p[1], double(r.y1));
  }
  // Tight: the extreme corners' pixels plus the 2-pixel margin.
  const auto near_lo = cam.pixel(lo[0], lo[1], lo[2]), near_hi = cam.pixel(hi[0], hi[1], lo[2]);
  EXPECT_LE(double(r.x0), near_lo[0]);
  EXPECT_GE(double(r.x0), near_lo[0] - 3.0);
  EXPECT_GE(double(r.y1), near_hi[1]);
  EXPECT_LE(double(r.y1), near_hi[1] + 3.0);
}

TEST(ScreenRect, WholeFrameWhenACornerIsBehindTheCamera) {
  const Camera cam;
  const PixelRect r = wtex::runtime::project_box(cam.m, {-0.1f, -0.1f, -1.0f}, {0.1f, 0.1f, 2.0f}, cam.width, cam.height);
  EXPECT_EQ(r, wtex::runtime::full_rect(cam.width, cam.height));
}

TEST(ScreenRect, EmptyWhenTheBoxIsOutsideTheFrame) {
  const Camera cam;
  // Far to the right: x/z = 5 puts every corner beyond u = 1660 > 320.
  const PixelRect r = wtex::runtime::project_box(cam.m, {10.0f, -0.1f, 2.0f}, {11.0f, 0.1f, 2.2f}, cam.width, cam.height);
  EXPECT_TRUE(r.empty());
}

TEST(ScreenRect, UniteKeepsBothAndIgnoresEmpty) {
  const PixelRect a{10, 20, 30, 40}, b{25, 5, 60, 35};
  EXPECT_EQ(wtex::runtime::unite(a, b), (PixelRect{10, 5, 60, 40}));
  EXPECT_EQ(wtex::runtime::unite(a, PixelRect{}), a);
  EXPECT_EQ(wtex::runtime::unite(PixelRect{}, b), b);
}

}  // namespace
