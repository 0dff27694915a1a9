// Copies the runtime's colour target into an application's image on the same
// device (GpuRenderer::render_view_into). Never installed.
#pragma once

#include "runtime/vk_context.h"
#include "runtime/vk_resources.h"
#include "sdk/include/wavetex/vulkan.h"

namespace wavetex::detail {

// Blits `frame` (GENERAL layout, as the viewer leaves it, and left so) into `target`
// (same size), moving target from old_layout to new_layout, and waits.
// Throws wavetex::Error naming the format when the device cannot blit to it.
void blit_frame(const wtex::runtime::Context& ctx, const wtex::runtime::Image& frame, const TargetImage& target);

}  // namespace wavetex::detail
