// The CPU side of a frame the governor rendered below full resolution: the
// top-left `rendered` pixels of the colour target stretched bilinearly to
// the output size (the window's blit does the same on the GPU). Vulkan-free.
#pragma once

#include "common/image/image.h"

namespace wtex::runtime {

// `src` holds the rendered pixels in its top-left rendered_w × rendered_h
// corner (1 <= rendered_w <= src.width, same for h); the result is
// out_w × out_h with src's channels, pixel centres mapped onto pixel
// centres, the 2×2 footprint clamped to the rendered corner.
ImageF upscale_bilinear(const ImageF& src, int rendered_w, int rendered_h, int out_w, int out_h);

}  // namespace wtex::runtime
