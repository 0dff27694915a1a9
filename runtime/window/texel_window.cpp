#include "runtime/window/texel_window.h"

#include <algorithm>

#include "runtime/texel_patch_frame.h"

namespace wtex::runtime::window {

Result<TexelWindowFrame> texel_window_frame(Viewer& viewer, const decode::AxisPositions& at, uint32_t width,
                                            uint32_t height) {
  auto view = texel_view(viewer.container(), at);
  if (!view) return view.error();
  // A square patch in a window of any shape: the smaller side, at least 1.
  const uint32_t side = std::max<uint32_t>(1, std::min(width, height));
  TexelWindowFrame f;
  auto img = render_texel_patch(viewer, view.value(), side, side, &f.timings);
  if (!img) return img.error();
  f.image = std::move(img.value());
  f.axis_positions = std::move(view->axis_positions);
  return f;
}

}  // namespace wtex::runtime::window
