// Smooth filling of the samples that carry no data, so that they cost the
// wavelet as few bits as possible (docs/encoder.md, "Fill rule"):
//  1. along the sampling axes, in axis order, each missing sample of a texel
//     is linearly interpolated between the nearest present samples on its
//     line (wrapping around on a periodic axis, holding the end value on an
//     open one); a line with no present sample waits for the next axis;
//  2. samples still missing after all axes (a texel never seen) become 0,
//     i.e. "the model alone";
//  3. the unused lower-right half of the patch copies its mirror image across
//     the anti-diagonal (atlas.h, mirror_texel).
// Every method (wavelet-texture, image-based, eigen-texture, JPEG 2000) fills
// its input with this same rule, so the comparison stays fair.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wtex::encoder {

// Step 1 and 2 for one texel's samples over the grid. `values` has
// grid_size entries, `present` marks the measured ones (updated in place as
// samples get filled). axis_sizes/periodic describe the row-major grid.
void fill_sampling_gaps(float* values, std::vector<uint8_t>& present, const std::vector<size_t>& axis_sizes,
                        const std::vector<bool>& periodic);

// Step 3 for a block laid out [x][y][g] (x slowest, g fastest) with m×m
// texels and `grid` samples per texel.
void mirror_unused_half(float* block, int m, size_t grid);

}  // namespace wtex::encoder
