// The clamped bilinear lookup of a per-texel quantity inside one face's m×m
// atlas patch, written once for the C++ readers of a patch: wtex-eval's
// image-space score (encoder/core/image_space_score.cpp) and the runtime's
// CPU reference render (runtime/cpu_reference_renderer.cpp).
// shaders/shade.frag computes the same lookup on the GPU (the sampler's
// linear filter at the clamped UV, or four texelFetch with these weights).
#pragma once

#include <algorithm>

namespace wtex::decode {

// The 2×2 texels a lookup blends: (x0, y0) .. (x0 + 1, y0 + 1), in texel
// coordinates inside the patch, and the weights of the right column (ax)
// and of the upper row (ay).
struct PatchFootprint {
  int x0 = 0, y0 = 0;
  float ax = 0, ay = 0;
};

// (u, v) are continuous patch coordinates (the barycentrics times m) with
// texel centres at integer + 1/2. The footprint is clamped to the patch, so
// a point near the patch's edge never reads the neighbouring face's patch:
// f = clamp(u − 1/2, 0, m − 1). m >= 2 (the atlas layout refuses less), so
// x0 + 1 and y0 + 1 stay inside the patch.
inline PatchFootprint patch_footprint(int m, float u, float v) {
  const float fx = std::clamp(u - 0.5f, 0.0f, static_cast<float>(m - 1));
  const float fy = std::clamp(v - 0.5f, 0.0f, static_cast<float>(m - 1));
  PatchFootprint p;
  p.x0 = std::min(static_cast<int>(fx), m - 2);
  p.y0 = std::min(static_cast<int>(fy), m - 2);
  p.ax = fx - static_cast<float>(p.x0);
  p.ay = fy - static_cast<float>(p.y0);
  return p;
}

// get(x, y) returns the quantity at texel (x, y) of the patch (a float or a
// glm vector). The sum runs (1−ay)((1−ax) v00 + ax v10) + ay((1−ax) v01 +
// ax v11), the order shade.frag uses, so the two agree to rounding.
template <typename Get>
auto patch_bilinear(const PatchFootprint& p, const Get& get) {
  return (1 - p.ay) * ((1 - p.ax) * get(p.x0, p.y0) + p.ax * get(p.x0 + 1, p.y0)) +
         p.ay * ((1 - p.ax) * get(p.x0, p.y0 + 1) + p.ax * get(p.x0 + 1, p.y0 + 1));
}

template <typename Get>
auto patch_bilinear(int m, float u, float v, const Get& get) {
  return patch_bilinear(patch_footprint(m, u, v), get);
}

}  // namespace wtex::decode
