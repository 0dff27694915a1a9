// The pixels a frame can touch, Vulkan-free: the projection of the mesh's
// bounding box. The draw clears and renders only the union of this frame's
// rectangle and the last one's (runtime/frame_renderer.h), so the clear of a
// 1280x720 target shrinks to the object's part of the screen.
#pragma once

#include <array>
#include <cstdint>

namespace wtex::runtime {

struct PixelRect {
  uint32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1)
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  uint64_t area() const { return empty() ? 0 : uint64_t(x1 - x0) * (y1 - y0); }
  bool operator==(const PixelRect&) const = default;
};

PixelRect full_rect(uint32_t width, uint32_t height);

// Smallest rectangle holding both (an empty one adds nothing).
PixelRect unite(const PixelRect& a, const PixelRect& b);

// Pixels covered by the box [lo, hi] under view_proj (column-major, to
// Vulkan clip space; viewport (0, 0, width, height)), widened by `margin`
// pixels and clamped to the frame. The whole frame when a corner is not in
// front of the camera (w <= 0): the projection of the box is then unbounded.
// Empty when the box lies outside the frame.
PixelRect project_box(const float view_proj[16], const std::array<float, 3>& lo, const std::array<float, 3>& hi,
                      uint32_t width, uint32_t height, uint32_t margin = 2);

}  // namespace wtex::runtime
