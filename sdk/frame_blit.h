// Copies the runtime's colour target into an application's image on the same
// device (GpuRenderer::render_view_into). Never installed.
#pragma once

#include "runtime/vk_context.h"
#include "runtime/vk_resources.h"
#include "sdk/include/wavetex/vulkan.h"

namespace wavetex::detail {

// Throws wavetex::Error naming the problem when `target` cannot take the
// blit: a format the device cannot blit to, or a final layout an image
// cannot be left in.
void check_blit_target(const wtex::runtime::Context& ctx, const TargetImage& target);
// Records the blit of `frame` (GENERAL layout, as the viewer leaves it, and
// left so) into `target` (same size), moving target from old_layout to
// new_layout. Call check_blit_target first.
void record_blit(VkCommandBuffer cb, const wtex::runtime::Image& frame, const TargetImage& target);
// The same blit submitted on the context's queue; waits.
void blit_frame(const wtex::runtime::Context& ctx, const wtex::runtime::Image& frame, const TargetImage& target);

}  // namespace wavetex::detail
