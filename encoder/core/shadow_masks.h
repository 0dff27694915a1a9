// Per-pixel cast-shadow state of every grid point, for the fits. The
// sampler reads a texel's value bilinearly from four pixels, each showing
// the surface point its own ray hit; a texel just outside a shadow edge then
// blends shadowed pixels into a sample that a shadow ray from the texel
// itself would call lit, and one dark sample pulls its albedo towards 0
// (docs/encoder.md, "Sampling"). Testing the four pixels instead marks a
// sample shadow-free only when everything it was read from was lit.
#pragma once

#include <cstdint>
#include <vector>

#include "encoder/core/capture_grid.h"
#include "encoder/core/depth_map.h"
#include "encoder/core/texel_sampler.h"

namespace wtex::encoder {

// One byte per pixel of the grid point's view: 1 where the depth map sees the
// mesh and every light that is on reaches that surface point (the point is
// rebuilt from the pixel's ray and depth); 0 where a light is blocked, lies
// behind the pixel's triangle, or the pixel misses the mesh.
struct ShadowMasks {
  int width = 0, height = 0;
  std::vector<std::vector<uint8_t>> lit;  // [grid point][y·width + x]
  uint64_t rays = 0;
};

// setup must have its views, lights, occlusion test and geometry filled.
ShadowMasks render_shadow_masks(const SamplerSetup& setup, const CaptureGrid& grid, const std::vector<DepthMap>& depth,
                        int threads);

}  // namespace wtex::encoder
